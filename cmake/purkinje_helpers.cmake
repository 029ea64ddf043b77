# purkinje_add_test(NAME name SRCS a_test.cc ... DEPS lib ... [LABELS l ...])
# Builds a GoogleTest executable into build/bin and registers each TEST with CTest.
function(purkinje_add_test)
  if(NOT PURKINJE_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "NAME" "SRCS;DEPS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SRCS})
  target_link_libraries(${T_NAME} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  set(labels unit)
  if(T_LABELS)
    set(labels ${T_LABELS})
  endif()
  purkinje_precompile_common_headers(${T_NAME})
  gtest_discover_tests(${T_NAME} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                       PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

# purkinje_add_benchmark(NAME name SRCS a_benchmark.cc ... DEPS lib ...)
function(purkinje_add_benchmark)
  if(NOT PURKINJE_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "NAME" "SRCS;DEPS" ${ARGN})
  add_executable(${B_NAME} ${B_SRCS})
  target_link_libraries(${B_NAME} PRIVATE ${B_DEPS} benchmark::benchmark benchmark::benchmark_main)
endfunction()

# The heavy third-party headers almost every file includes, precompiled once per target: on a
# 2-core CI machine this cuts the build by parsing Eigen/OpenCV/JSON once instead of per file.
option(PURKINJE_PRECOMPILED_HEADERS "Precompile common third-party headers" ON)
function(purkinje_precompile_common_headers target)
  if(PURKINJE_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE
      <Eigen/Core> <Eigen/Dense> <Eigen/Geometry>
      <opencv2/core.hpp> <opencv2/imgproc.hpp>
      <nlohmann/json.hpp> <fmt/format.h>
      <algorithm> <cmath> <map> <memory> <optional> <string> <vector>)
  endif()
endfunction()

# purkinje_add_library(NAME lib DIR dir DEPS ...)
# One library per top-level component. Sources are found by glob so that files added side by
# side (x.h, x.cc, x_test.cc, x_benchmark.cc) need no CMake edits:
#   *.cc                 -> the library
#   *_test.cc            -> one GoogleTest executable `${NAME}_tests` (label "unit")
#   *_benchmark.cc       -> one Google Benchmark executable `${NAME}_benchmark`
function(purkinje_add_library)
  cmake_parse_arguments(L "" "NAME;DIR" "DEPS" ${ARGN})
  file(GLOB_RECURSE all_cc CONFIGURE_DEPENDS ${L_DIR}/*.cc)
  set(lib_srcs)
  set(test_srcs)
  set(bench_srcs)
  foreach(f ${all_cc})
    if(f MATCHES "_test\\.cc$")
      list(APPEND test_srcs ${f})
    elseif(f MATCHES "_benchmark\\.cc$")
      list(APPEND bench_srcs ${f})
    else()
      list(APPEND lib_srcs ${f})
    endif()
  endforeach()
  add_library(${L_NAME} STATIC ${lib_srcs})
  target_include_directories(${L_NAME} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(${L_NAME} PUBLIC ${L_DEPS})
  purkinje_precompile_common_headers(${L_NAME})
  if(test_srcs)
    purkinje_add_test(NAME ${L_NAME}_tests SRCS ${test_srcs} DEPS ${L_NAME})
    if(TARGET ${L_NAME}_tests)
      target_precompile_headers(${L_NAME}_tests PRIVATE <gtest/gtest.h>)
    endif()
  endif()
  if(bench_srcs)
    purkinje_add_benchmark(NAME ${L_NAME}_benchmark SRCS ${bench_srcs} DEPS ${L_NAME})
  endif()
endfunction()
