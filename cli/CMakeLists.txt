add_executable(hribench
  main.cpp
  command_support.cpp
  run_command.cpp)
target_link_libraries(hribench PRIVATE hribench_bench CLI11::CLI11 fmt::fmt)
target_compile_options(hribench PRIVATE ${HRIBENCH_WARNINGS})
# the binary sits at the top of the build tree, where the README's commands expect it
set_target_properties(hribench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
