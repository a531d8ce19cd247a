configure_file(src/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/hribench/bench/version.h)
# Every source in src/ belongs to the library; the glob lets a new module land in one file.
file(GLOB HRIBENCH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hribench_bench STATIC ${HRIBENCH_BENCH_SOURCES})
target_include_directories(hribench_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hribench_bench PUBLIC hribench_sim yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(hribench_bench PRIVATE ${HRIBENCH_WARNINGS})
