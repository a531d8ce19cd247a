hribench_bench_library(plot PRIVATE hribench_io fmt::fmt)
