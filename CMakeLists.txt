cmake_minimum_required(VERSION 3.25)
project(curio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CURIO_BUILD_TESTS "Build the test suite" ON)
option(CURIO_BUILD_BENCH "Build the benchmarks" ON)
option(CURIO_TEST_IMAGE "Also test the container image (docker/test-image.sh; slow, needs root)" OFF)
option(CURIO_WERROR "Treat warnings in project code as errors" ON)
# Sanitizer builds (scripts/sanitize.sh): "address,undefined" or "thread".
set(CURIO_SANITIZE "" CACHE STRING "Sanitizers to build everything with (e.g. address,undefined or thread)")
option(CURIO_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
# Unity builds (16 files a unit) compile a clean tree in well under half the time (a Release
# build on 2 cores: 299 s against 724 s, docs/fuzzing.md), which CI and a fresh machine need;
# after an edit the whole unit of the file recompiles, so when iterating on one file
# -DCURIO_UNITY_BUILD=OFF may be quicker. The sampler kernels, built with their own -m flags,
# are never merged (CMake leaves files with COMPILE_OPTIONS out of units).
option(CURIO_UNITY_BUILD "Compile 16 source files a unit" ON)
set(CMAKE_UNITY_BUILD ${CURIO_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)

# Project code is warning-clean; -ffp-contract=off keeps float results identical
# between the portable and the vectorised sampler kernels (no FMA fusion).
set(CURIO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast)
if(CURIO_WERROR)
  list(APPEND CURIO_WARNINGS -Werror)
endif()
add_compile_options(-ffp-contract=off)
if(CURIO_SANITIZE)
  add_compile_options(-fsanitize=${CURIO_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${CURIO_SANITIZE})
endif()
if(CURIO_FUZZ)
  # Coverage for the fuzzers in every library they reach.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Threads REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d)
find_package(CLI11 CONFIG QUIET)

add_subdirectory(core)
add_subdirectory(json)
add_subdirectory(tools/remote)
add_subdirectory(tools/curio)
add_subdirectory(server)
add_subdirectory(tools/load)

if(CURIO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(CURIO_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
