# Tests of sweeps, statistics, shards, merge and the Slurm job array.
hribench_test(sweep_expansion_test sweep_expansion_test.cpp)
hribench_test(sweep_stats_test sweep_stats_test.cpp)
hribench_test(sweep_results_test sweep_results_test.cpp)
hribench_test(sweep_report_test sweep_report_test.cpp)
hribench_test(sweep_run_test sweep_run_test.cpp)
hribench_test(sweep_physics_test sweep_physics_test.cpp)
hribench_test(sweep_cli_test sweep_cli_test.cpp)
# the kill-and-resume and bad-input tests drive the real command
target_compile_definitions(sweep_cli_test PRIVATE HRIBENCH_BINARY="$<TARGET_FILE:hribench>")
add_dependencies(sweep_cli_test hribench)

# a single-node Slurm on localhost runs the sweep as a job array (needs slurmctld, slurmd,
# slurm-client and munge; fails rather than skips without them)
add_test(NAME slurm_job_array_matches_unsharded_sweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:hribench>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_job_array_matches_unsharded_sweep PROPERTIES
  TIMEOUT 240 RUN_SERIAL TRUE LABELS slurm)
