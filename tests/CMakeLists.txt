include(GoogleTest)
function(hribench_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hribench_bench GTest::gtest_main GTest::gmock)
  target_compile_options(${name} PRIVATE ${HRIBENCH_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30
    PROPERTIES ENVIRONMENT "HRIBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

hribench_test(kinematics_test sim/kinematics_test.cpp)
hribench_test(motor_test sim/motor_test.cpp)
hribench_test(arm_test sim/arm_test.cpp)
hribench_test(sonar_test sim/sonar_test.cpp)
hribench_test(algorithm_test controller/algorithm_test.cpp)
hribench_test(scenario_run_test bench/scenario_run_test.cpp)
hribench_test(scenario_yaml_test bench/scenario_yaml_test.cpp)

# every shipped scenario, both algorithms, against the output contract checker
set(HRIBENCH_CHECK_OUTPUTS "${PROJECT_SOURCE_DIR}/../shared/tools/check-outputs" CACHE FILEPATH
    "The output-contract checker (shared/tools/check-outputs)")
add_test(NAME scenarios_keep_output_contract
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_scenarios.sh $<TARGET_FILE:hribench>
          ${PROJECT_SOURCE_DIR}/scenarios ${HRIBENCH_CHECK_OUTPUTS} ${CMAKE_CURRENT_BINARY_DIR}/scenario_runs)
set_tests_properties(scenarios_keep_output_contract PROPERTIES SKIP_RETURN_CODE 77)

# each later area keeps its tests in its own folder and list
add_subdirectory(repro)
add_subdirectory(fil)
add_subdirectory(sweep)
