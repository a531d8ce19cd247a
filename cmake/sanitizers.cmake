# Sanitizer and fuzzing builds of the host code (docs/testing.md, "Hostile input").
#
# HRIBENCH_SANITIZE=ON builds every host target with AddressSanitizer and
# UndefinedBehaviorSanitizer (any UB report aborts the program, so a test fails on it).
# HRIBENCH_FUZZ=ON needs clang: it implies HRIBENCH_SANITIZE, instruments the host code
# for libFuzzer's coverage and builds the fuzz targets of tests/fuzz. Neither reaches the
# AVR builds: the firmware is its own CMake project (firmware/CMakeLists.txt) and
# controller_avr calls avr-g++ with its own flags, so both stay as they are.
option(HRIBENCH_SANITIZE "Build the host code with ASan and UBSan" OFF)
option(HRIBENCH_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang; implies HRIBENCH_SANITIZE)" OFF)

if(HRIBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HRIBENCH_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(HRIBENCH_SANITIZE ON CACHE BOOL "Build the host code with ASan and UBSan" FORCE)
  # coverage feedback for libFuzzer in every library; the fuzz targets link the driver
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(HRIBENCH_SANITIZE)
  # frame pointers and line tables (no full debug information: it doubles the link time)
  # for readable reports; recovery off so that a UB report
  # is a failure, not a line in a log nobody reads
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(-fsanitize=address,undefined)
  # The build type's optimisation stays (-O3 for Release): -O1, ASan's usual advice, was
  # measured to compile no faster here (docs/testing.md, "Stage times").
  message(STATUS "hribench: host code built with AddressSanitizer and UndefinedBehaviorSanitizer")
endif()
