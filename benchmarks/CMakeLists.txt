add_executable(bench_run run_benchmark.cpp)
target_link_libraries(bench_run PRIVATE hribench_core benchmark::benchmark)
target_compile_options(bench_run PRIVATE ${HRIBENCH_WARNINGS})
include(${CMAKE_CURRENT_SOURCE_DIR}/fil_benchmark.cmake)

add_executable(bench_sweep sweep_benchmark.cpp)
target_link_libraries(bench_sweep PRIVATE hribench_sweep benchmark::benchmark)
target_compile_options(bench_sweep PRIVATE ${HRIBENCH_WARNINGS})

add_executable(bench_people people_benchmark.cpp)
target_link_libraries(bench_people PRIVATE hribench_core benchmark::benchmark)
target_compile_options(bench_people PRIVATE ${HRIBENCH_WARNINGS})
