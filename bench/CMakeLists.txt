configure_file(src/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/hribench/bench/version.h)
add_library(hribench_bench STATIC
  src/scenario.cpp
  src/scenario_yaml.cpp
  src/metrics.cpp
  src/runner.cpp
  src/outputs.cpp
  src/trace.cpp
  src/gnuplot.cpp)
target_include_directories(hribench_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hribench_bench PUBLIC hribench_sim yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(hribench_bench PRIVATE ${HRIBENCH_WARNINGS})
