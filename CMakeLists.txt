cmake_minimum_required(VERSION 3.20)
project(sph_vv VERSION 0.1 LANGUAGES CXX)

# One place for options, dependencies, warnings and threads.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Nothing here reads errno: without this, every sqrt carries a branch to a library call for
# negative arguments, which keeps the per-pair loops from being compiled tight.
add_compile_options(-fno-math-errno)
# ./vv test --sanitize: AddressSanitizer + UndefinedBehaviorSanitizer on everything built here
# (build-sanitize/, RelWithDebInfo: -O2 -g for stacks with lines); any report aborts the test that
# hit it (-fno-sanitize-recover), so a clean ctest run is a clean sanitizer run. With clang (what
# ./vv configures there) the same tree carries libFuzzer's coverage instrumentation and builds the
# scene fuzzer (verification/scene_fuzzer), so one sanitized build serves both.
option(VV_SANITIZE "Build with -fsanitize=address,undefined" OFF)
set(VV_FUZZ OFF)
if(VV_SANITIZE)
  set(VV_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${VV_SANITIZE_FLAGS})
  add_link_options(${VV_SANITIZE_FLAGS})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(VV_FUZZ ON)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()
find_program(CCACHE_PROGRAM ccache)  # optional: speeds up rebuilds where it is installed
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(GSL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Gnuplot REQUIRED)
find_package(benchmark REQUIRED)

# Warnings for our code only (third-party headers are included as SYSTEM by their targets).
add_library(vv_warnings INTERFACE)
target_compile_options(vv_warnings INTERFACE -Wall -Wextra -Wpedantic)

enable_testing()
include(cmake/VVCase.cmake)

# Where every case writes its results and the report is rendered.
set(VV_REPORT_DIR ${CMAKE_BINARY_DIR}/report)
set(VV_RESULTS_DIR ${VV_REPORT_DIR}/results)
file(MAKE_DIRECTORY ${VV_RESULTS_DIR})

add_subdirectory(solver)
add_subdirectory(verification)
add_subdirectory(validation)
add_subdirectory(reports)
add_subdirectory(cluster)
add_subdirectory(bench)
