hribench_bench_library(io PRIVATE fmt::fmt)
