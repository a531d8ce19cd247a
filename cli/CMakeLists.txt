# Every *_command.cpp registers itself (see commands.h); the glob picks up new commands.
file(GLOB HRIBENCH_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
add_executable(hribench
  main.cpp
  commands.cpp
  command_support.cpp
  ${HRIBENCH_COMMAND_SOURCES})
target_link_libraries(hribench PRIVATE hribench_bench CLI11::CLI11 fmt::fmt)
target_compile_options(hribench PRIVATE ${HRIBENCH_WARNINGS})
# the binary sits at the top of the build tree, where the README's commands expect it
set_target_properties(hribench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
