hribench_bench_library(repro PUBLIC hribench_core hribench_plot PRIVATE fmt::fmt)
