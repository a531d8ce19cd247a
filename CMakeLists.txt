cmake_minimum_required(VERSION 3.25)
project(hribench VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HRIBENCH_BUILD_TESTS "Build the test suite" ON)
option(HRIBENCH_BUILD_BENCHMARKS "Build the benchmarks" ON)
# A second build directory of the same tree (the sanitizer stage's build-asan/) can run
# firmware-in-the-loop on the firmware another one already cross-built: the AVR code does
# not depend on the host compiler or its flags, so building it again would only cost time.
# Given, controller_avr, its freestanding check and the firmware are not built here.
set(HRIBENCH_PREBUILT_FIRMWARE_ELF "" CACHE FILEPATH
    "A firmware ELF built by another build directory of this tree, for FIL (empty: build it here)")

# the host code is C++20; the controller library sets C++14 on itself
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(HRIBENCH_WARNINGS -Wall -Wextra -Wpedantic)
# HRIBENCH_SANITIZE (ASan + UBSan) and HRIBENCH_FUZZ (libFuzzer targets, clang)
include(cmake/sanitizers.cmake)
# how the hot path is compiled, and HRIBENCH_LTO: link-time optimisation (gcc, Release)
include(cmake/optimisation.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(bench)
# the Mega 2560 firmware and firmware-in-the-loop, when gcc-avr and simavr are installed
add_subdirectory(firmware)
add_subdirectory(fil)
# the command last: it links every library, and fil_command.cpp only when fil/ is built
add_subdirectory(cli)
# the native run's hot path, inlined across files in the programs that run it for speed
hribench_hot_path(hribench_controller hribench_sim hribench_core)
hribench_lto_link(hribench)

if(HRIBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(HRIBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
  hribench_lto_link(bench_run bench_people bench_sweep)
endif()
