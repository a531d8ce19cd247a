hribench_bench_library(sweep PUBLIC hribench_core hribench_plot Threads::Threads PRIVATE fmt::fmt)
