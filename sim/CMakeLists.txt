# sim/: synthetic IR eyes, subjects, console, endoscope and dVRK with exact ground truth.
purkinje_add_library(NAME purkinje_sim DIR ${CMAKE_CURRENT_SOURCE_DIR} DEPS purkinje_core)
# GCC 12 warns (-W[maybe-]uninitialized) inside its own AVX-512 intrinsic headers, on the
# self-initialised _mm512_undefined_* operands of unmasked intrinsics, once they are inlined
# into the packet tracer's AVX-512 kernels: a false positive, silenced for that file only.
set_source_files_properties(
  eye/packet_tracer_avx512.cc PROPERTIES COMPILE_OPTIONS
                                         "-Wno-uninitialized;-Wno-maybe-uninitialized")

# The endoscope view (sim/endoscope/) renders off-screen with OSMesa (llvmpipe) and loads its
# meshes with assimp. Debian: libosmesa6-dev, libassimp-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(NOT OSMESA_FOUND)
  message(FATAL_ERROR "OSMesa not found (pkg-config 'osmesa'): the endoscope renderer needs it; "
                      "install libosmesa6-dev")
endif()
find_package(assimp REQUIRED)
target_link_libraries(purkinje_sim PUBLIC PkgConfig::OSMESA assimp::assimp)
