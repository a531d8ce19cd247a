# The bench: eight libraries with one-way dependencies (docs/architecture.md).
#   io     whole-file reads and atomic writes                      (leaf)
#   plot   gnuplot runner and the common look of every figure     -> io
#   core   scenarios, strict YAML, the native board and world driver, metrics, traces,
#          run directories, CSV                                    -> io, sim, controller
#   repro  the paper's reproduction: demo, Fig. 7/8, Table III, calibration, coverage,
#          theory                                                  -> core, plot
#   sweep  sweep files, expansion, runner, results, statistics, report, merge -> core, plot
#   search the worst case a person can make within bounds: the cross-entropy method,
#          a random search beside it, resume, report      -> core, sweep, plot
#   view   run directories as one self-contained HTML replay, and as MCAP  -> core, io
#   lab    the real robot: serial port, frame stream, recordings and tracks -> core, io,
#          controller
# Each library globs its own src/, so a new module lands in one file.
function(hribench_bench_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(hribench_${name} STATIC ${sources})
  target_include_directories(hribench_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(hribench_${name} PRIVATE ${HRIBENCH_WARNINGS})
  target_link_libraries(hribench_${name} ${ARGN})
endfunction()

add_subdirectory(io)
add_subdirectory(plot)
add_subdirectory(core)
add_subdirectory(repro)
add_subdirectory(sweep)
add_subdirectory(search)
add_subdirectory(view)
add_subdirectory(lab)
