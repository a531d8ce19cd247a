# How the native run's hot path is compiled (docs/performance.md, "How the hot path is built").
#
# Two things, both changing no result (checked with scripts/record-outputs and the golden
# record):
#
# 1. gcc compiles the hot path with -fno-math-errno -fno-trapping-math. No code here reads
#    errno after a maths call or the floating-point exception flags, so what they give up is
#    never looked at; the flags that let gcc change a value (-fassociative-math,
#    -ffinite-math-only, -fno-signed-zeros, -freciprocal-math) stay off. What they buy:
#    std::lround and std::llround become an inline, exact rounding instead of a libm call,
#    and sqrt loses its errno branch.
#
# 2. Link-time optimisation. A run's hot path crosses three libraries (controller, sim, core) and many small functions
# in separate files (the arm's kinematics, a track's position, the wheel sums); gcc -flto
# inlines across them. It changes no result: x86-64 code uses SSE2 arithmetic, there is no
# FMA contraction without -mfma, and inlining keeps IEEE semantics, so every output stays
# byte for byte (checked with scripts/record-outputs).
#
# Off by default. The libraries are compiled with fat LTO objects (machine code as well as
# GIMPLE), but gcc's linker plugin optimises the GIMPLE at every link that finds it, so every
# test executable then pays for a whole-program optimisation too: about 6 minutes more per
# full build on two cores, which the CI's time budget does not have. Linking the tests with
# -fno-lto instead fails: the archive's index (written through the plugin) names symbols
# that only the GIMPLE defines, and ld pulls the same member twice. hribench_lto_link(TARGET)
# marks a program to link with -flto. Release builds with gcc only; the sanitizer and fuzz
# builds (clang) and every other build type are unchanged.
option(HRIBENCH_LTO "Link-time optimisation of hribench and the benchmarks (gcc, Release)" OFF)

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

# hribench_hot_path(TARGET...): compile these libraries with the maths flags of (1) and, when
# link-time optimisation is on, with fat LTO objects.
function(hribench_hot_path)
  foreach(target IN LISTS ARGN)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -fno-math-errno -fno-trapping-math)
    endif()
    if(HRIBENCH_LTO_ACTIVE)
      set_target_properties(${target} PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
      # after CMake's own -fno-fat-lto-objects on the command line, so this one wins
      target_compile_options(${target} PRIVATE -ffat-lto-objects)
    endif()
  endforeach()
endfunction()

# hribench_lto_link(TARGET...): link these executables with link-time optimisation.
function(hribench_lto_link)
  if(HRIBENCH_LTO_ACTIVE)
    foreach(target IN LISTS ARGN)
      set_target_properties(${target} PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
    endforeach()
  endif()
endfunction()
