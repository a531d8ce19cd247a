# Every *_command.cpp registers itself (see commands.h); the glob picks up new commands.
# fil_command.cpp needs libsimavr and is built only when the FIL library is (fil/).
file(GLOB HRIBENCH_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
list(REMOVE_ITEM HRIBENCH_COMMAND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fil_command.cpp)
add_executable(hribench
  main.cpp
  commands.cpp
  command_support.cpp
  lab_support.cpp
  worst_replays.cpp
  ${HRIBENCH_COMMAND_SOURCES})
target_link_libraries(hribench PRIVATE hribench_core hribench_repro hribench_sweep hribench_search hribench_plot
                                       hribench_view hribench_lab
                                       CLI11::CLI11 fmt::fmt)
target_compile_options(hribench PRIVATE ${HRIBENCH_WARNINGS})
if(HRIBENCH_HAVE_FIL)
  target_sources(hribench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fil_command.cpp)
  target_link_libraries(hribench PRIVATE hribench_fil)
endif()
# the binary sits at the top of the build tree, where the README's commands expect it
set_target_properties(hribench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
