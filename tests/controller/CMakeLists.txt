hribench_test(algorithm_test algorithm_test.cpp)
hribench_test(telemetry_test telemetry_test.cpp)
hribench_test(actuation_test actuation_test.cpp)
