add_executable(bench_run run_benchmark.cpp)
target_link_libraries(bench_run PRIVATE hribench_bench benchmark::benchmark)
target_compile_options(bench_run PRIVATE ${HRIBENCH_WARNINGS})
