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
