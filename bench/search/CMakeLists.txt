hribench_bench_library(search PUBLIC hribench_core hribench_sweep hribench_plot Threads::Threads
                       PRIVATE fmt::fmt)
