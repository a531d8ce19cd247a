# Link-time optimisation of the native run (docs/performance.md, "Link-time optimisation").
#
# A run's hot path crosses three libraries (controller, sim, core) and many small functions
# in separate files (the arm's kinematics, a track's position, the wheel sums); gcc -flto
# inlines across them. It changes no result: x86-64 code uses SSE2 arithmetic, there is no
# FMA contraction without -mfma, and inlining keeps IEEE semantics, so every output stays
# byte for byte (checked with scripts/record-outputs).
#
# The libraries are compiled with fat LTO objects: they carry machine code as well as GIMPLE,
# so the test executables link them the ordinary way, and only the programs whose speed is
# measured pay for the link-time optimisation (about a minute each on two cores):
# hribench_lto_link(TARGET) marks one of them. Release builds with gcc only; the sanitizer
# and fuzz builds (clang) and every other build type are unchanged.
option(HRIBENCH_LTO "Link-time optimisation of hribench and the benchmarks (gcc, Release)" ON)

set(HRIBENCH_LTO_ACTIVE OFF)
if(HRIBENCH_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND NOT HRIBENCH_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT hribench_ipo_ok OUTPUT hribench_ipo_why LANGUAGES CXX)
  if(hribench_ipo_ok)
    set(HRIBENCH_LTO_ACTIVE ON)
  else()
    message(STATUS "hribench: no link-time optimisation (${hribench_ipo_why})")
  endif()
endif()

# hribench_lto_objects(TARGET...): compile these libraries with fat LTO objects.
function(hribench_lto_objects)
  if(HRIBENCH_LTO_ACTIVE)
    foreach(target IN LISTS ARGN)
      set_target_properties(${target} PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
      # after CMake's own -fno-fat-lto-objects on the command line, so this one wins
      target_compile_options(${target} PRIVATE -ffat-lto-objects)
    endforeach()
  endif()
endfunction()

# hribench_lto_link(TARGET...): link these executables with link-time optimisation.
function(hribench_lto_link)
  if(HRIBENCH_LTO_ACTIVE)
    foreach(target IN LISTS ARGN)
      set_target_properties(${target} PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
    endforeach()
  endif()
endfunction()
