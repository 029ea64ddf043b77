cmake_minimum_required(VERSION 3.22)
project(purkinje VERSION 0.1.0 LANGUAGES C CXX)

# Purkinje: stereo IR eye-gaze tracker for surgical robotics (core/), its synthetic
# testbed (sim/) and evaluation protocols (eval/). See README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(PURKINJE_BUILD_TESTS "Build GoogleTest targets" ON)
option(PURKINJE_BUILD_BENCHMARKS "Build Google Benchmark targets" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-sign-compare)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d objdetect ml videoio highgui)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

if(PURKINJE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(PURKINJE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

include(cmake/purkinje_helpers.cmake)

# The source directory, so tests and tools can find scenes/ and assets/ at run time.
set(PURKINJE_SOURCE_DIR ${CMAKE_SOURCE_DIR})
add_compile_definitions(PURKINJE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(app)
if(PURKINJE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
