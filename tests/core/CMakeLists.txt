hribench_test(scenario_run_test scenario_run_test.cpp)
hribench_test(scenario_yaml_test scenario_yaml_test.cpp)
hribench_test(strict_yaml_test strict_yaml_test.cpp)
hribench_test(native_timing_test native_timing_test.cpp)
hribench_test(metrics_test metrics_test.cpp)
hribench_test(base_move_test base_move_test.cpp)
hribench_test(run_dir_test run_dir_test.cpp)
hribench_test(trace_test trace_test.cpp)
hribench_test(run_dir_reader_test run_dir_reader_test.cpp)
hribench_test(hostile_input_test hostile_input_test.cpp)
hribench_test(people_run_test people_run_test.cpp)
hribench_test(people_step_fidelity_test people_step_fidelity_test.cpp SLOW_CASES
  "PeopleStepFidelity.TwoHundredRandomReactiveScenarios")
# the crowd it shares with the people benchmark
target_include_directories(people_step_fidelity_test PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
hribench_test(social_metrics_test social_metrics_test.cpp)
hribench_test(ssm_test ssm_test.cpp)
hribench_test(new_algorithms_test new_algorithms_test.cpp)
hribench_test(faults_test faults_test.cpp)
hribench_test(robot_params_test robot_params_test.cpp)
# adaptive against reference step; the 200 random scenarios take seconds natively, minutes
# under the sanitizers
hribench_test(step_fidelity_test step_fidelity_test.cpp SLOW_CASES
  "StepFidelity.TwoHundredRandomScriptedScenarios")
hribench_test(scenario_fit_test scenario_fit_test.cpp)
hribench_test(mcu_fault_test mcu_fault_test.cpp)
