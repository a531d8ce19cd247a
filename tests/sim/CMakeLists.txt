hribench_test(kinematics_test kinematics_test.cpp)
hribench_test(motor_test motor_test.cpp)
hribench_test(arm_test arm_test.cpp)
hribench_test(sonar_test sonar_test.cpp)
