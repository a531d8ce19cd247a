# Tests of sweeps, statistics, shards and merge (the command and the Slurm job array are
# run in tests/cli; their inputs are in data/).
hribench_test(sweep_expansion_test sweep_expansion_test.cpp)
hribench_test(input_messages_test input_messages_test.cpp)
hribench_test(sweep_stats_test sweep_stats_test.cpp)
hribench_test(sweep_results_test sweep_results_test.cpp)
hribench_test(sweep_report_test sweep_report_test.cpp)
hribench_test(sweep_run_test sweep_run_test.cpp)
hribench_test(sweep_physics_test sweep_physics_test.cpp)
hribench_test(sweep_worst_runs_test sweep_worst_runs_test.cpp)
hribench_test(hostile_sweep_input_test hostile_sweep_input_test.cpp)
