hribench_bench_library(core PUBLIC hribench_io hribench_sim hribench_controller yaml-cpp
                       nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
configure_file(src/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/hribench/core/version.h)
target_include_directories(hribench_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
