# every shipped scenario, both algorithms, against the output contract checker
add_test(NAME scenarios_keep_output_contract
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_scenarios.sh $<TARGET_FILE:hribench>
          ${PROJECT_SOURCE_DIR}/scenarios ${HRIBENCH_CHECK_OUTPUTS} ${CMAKE_CURRENT_BINARY_DIR}/scenario_runs)
set_tests_properties(scenarios_keep_output_contract PROPERTIES SKIP_RETURN_CODE 77)

# bad input of every kind: one message form, exit status 2, nothing written
hribench_test(input_errors_cli_test input_errors_cli_test.cpp)
target_compile_definitions(input_errors_cli_test PRIVATE HRIBENCH_EXE="$<TARGET_FILE:hribench>")
add_dependencies(input_errors_cli_test hribench)
