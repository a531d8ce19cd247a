# Every *_command.cpp registers itself (see commands.h); the glob picks up new commands.
# fil_command.cpp needs libsimavr and is built only when the FIL library is (fil/).
file(GLOB HRIBENCH_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
list(REMOVE_ITEM HRIBENCH_COMMAND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fil_command.cpp)
# The command's objects, compiled once: the hribench executable is them and the libraries;
# a build with another algorithm list (hribench_variant below) links the same objects.
add_library(hribench_cli OBJECT
  main.cpp
  commands.cpp
  command_support.cpp
  lab_support.cpp
  worst_replays.cpp
  ${HRIBENCH_COMMAND_SOURCES})
target_link_libraries(hribench_cli PUBLIC hribench_core hribench_repro hribench_sweep hribench_search hribench_plot
                                          hribench_view hribench_lab
                                          CLI11::CLI11 fmt::fmt)
target_compile_options(hribench_cli PRIVATE ${HRIBENCH_WARNINGS})
if(HRIBENCH_HAVE_FIL)
  target_sources(hribench_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fil_command.cpp)
  target_link_libraries(hribench_cli PUBLIC hribench_fil)
endif()

add_executable(hribench)
target_link_libraries(hribench PRIVATE hribench_cli)
# the binary sits at the top of the build tree, where the README's commands expect it
set_target_properties(hribench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# hribench_variant(TARGET USER_DIRS OUT_DIR): the executable TARGET in OUT_DIR, the command
# with the built-in algorithms and those of USER_DIRS (directories with an algorithm.cmake,
# relative to the source tree or absolute), as -DHRIBENCH_USER_ALGORITHMS would build it.
# Only the registry (controller/src/algorithms.cpp), the native runner's instances
# (bench/core/src/algorithm_instances.cpp) and the user's sources include the algorithm
# list, so only they are compiled again; they are linked as objects, ahead of the
# libraries, so the libraries' own registry and instances are never pulled in.
function(hribench_variant target user_dirs out_dir)
  set(include ${CMAKE_CURRENT_BINARY_DIR}/${target}-generated/include)
  hribench_collect_algorithms(${PROJECT_SOURCE_DIR} "${user_dirs}" ${include})
  set(user_sources ${HRIBENCH_ALGORITHM_SOURCES})
  list(REMOVE_ITEM user_sources ${HRIBENCH_CONTROLLER_SOURCES})
  add_library(${target}_registry OBJECT ${PROJECT_SOURCE_DIR}/controller/src/algorithms.cpp
                                        ${user_sources})
  target_include_directories(${target}_registry BEFORE PRIVATE ${include})
  target_link_libraries(${target}_registry PRIVATE hribench_controller)
  set_target_properties(${target}_registry PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
  target_compile_options(${target}_registry PRIVATE ${HRIBENCH_WARNINGS}
                                                    ${HRIBENCH_CONTROLLER_FLAGS})
  add_library(${target}_instances OBJECT
              ${PROJECT_SOURCE_DIR}/bench/core/src/algorithm_instances.cpp)
  target_include_directories(${target}_instances BEFORE PRIVATE ${include})
  target_link_libraries(${target}_instances PRIVATE hribench_core)
  add_executable(${target})
  target_link_libraries(${target} PRIVATE ${target}_registry ${target}_instances hribench_cli)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${out_dir})
endfunction()
