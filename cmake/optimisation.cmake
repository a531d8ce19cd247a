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
# 2. Link-time optimisation of `hribench` and the benchmarks (hribench_lto_link), on by
#    default for gcc Release builds. A run's hot path crosses three libraries (controller,
#    sim, core) and many small functions in separate files (the arm's kinematics, a track's
#    position, the wheel sums); gcc -flto inlines across them. It changes no result: x86-64
#    code uses SSE2 arithmetic, there is no FMA contraction without -mfma, and inlining keeps
#    IEEE semantics, so every output stays byte for byte (checked with scripts/record-outputs).
#
#    The hot libraries are compiled to fat LTO objects: GIMPLE for the programs that link with
#    -flto, machine code for everything else. Every other executable (the tests, the tools)
#    links with -fno-lto, so gcc's linker plugin never sees the GIMPLE there and no link but
#    those four runs a whole-program optimisation (with every test LTO-linked, relinking 92
#    targets after a sim/ change took 6 min 24 s on two cores). For that the archives need an
#    index of their machine code. A fat object has two symbol tables, the ELF one and the
#    GIMPLE one, and binutils' ar and ranlib (gcc-ar or not: they load the LTO plugin from
#    bfd-plugins by themselves) index the GIMPLE one. It also names inline and template
#    functions the machine code does not define (inlined, or left to libstdc++.so, e.g.
#    std::string::_M_create). A library comes twice on a link line
#    as CMake writes them, and at its second place ld loads a member again for such a symbol
#    that is still undefined (libgtest.a's std::string::_M_create made it load faults.cpp.o
#    twice) and reports every symbol of that member as a multiple definition. Naming the format
#    to ar (--target, the linker's default one) makes it read the ELF symbol table only;
#    the -flto links still work: ld picks members by their machine code's symbols, then the
#    plugin reads their GIMPLE. Release builds with gcc only; the sanitizer and fuzz builds
#    (clang) and every other build type are unchanged.
#    -DHRIBENCH_LTO=OFF builds everything without it.
option(HRIBENCH_LTO "Link-time optimisation of hribench and the benchmarks (gcc, Release)" ON)

set(HRIBENCH_LTO_ACTIVE OFF)
if(HRIBENCH_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND NOT HRIBENCH_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT hribench_ipo_ok OUTPUT hribench_ipo_why LANGUAGES CXX)
  # the object format's BFD name (elf64-x86-64 here), for ar --target
  execute_process(COMMAND ${CMAKE_LINKER} --print-output-format OUTPUT_VARIABLE hribench_bfd_format
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE hribench_bfd_rc)
  if(NOT hribench_ipo_ok)
    message(STATUS "hribench: no link-time optimisation (${hribench_ipo_why})")
  elseif(NOT hribench_bfd_rc EQUAL 0 OR hribench_bfd_format STREQUAL "")
    message(STATUS "hribench: no link-time optimisation (${CMAKE_LINKER} names no object format)")
  else()
    set(HRIBENCH_LTO_ACTIVE ON)
    message(STATUS "hribench: link-time optimisation of hribench and the benchmarks")
    # the hot libraries' archives (the only IPO ones), indexed from their machine code
    set(CMAKE_CXX_ARCHIVE_CREATE_IPO
        "<CMAKE_AR> --target=${hribench_bfd_format} qc <TARGET> <LINK_FLAGS> <OBJECTS>")
    set(CMAKE_CXX_ARCHIVE_APPEND_IPO
        "<CMAKE_AR> --target=${hribench_bfd_format} q <TARGET> <LINK_FLAGS> <OBJECTS>")
    set(CMAKE_CXX_ARCHIVE_FINISH_IPO "<CMAKE_AR> --target=${hribench_bfd_format} s <TARGET>")
    # every executable or shared library that does not ask for -flto links the machine code
    add_link_options("$<$<NOT:$<BOOL:$<TARGET_PROPERTY:INTERPROCEDURAL_OPTIMIZATION>>>:-fno-lto>")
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
