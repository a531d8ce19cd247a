hribench_test(algorithm_test algorithm_test.cpp)
hribench_test(telemetry_test telemetry_test.cpp)
hribench_test(actuation_test actuation_test.cpp)

# the freestanding check of controller_avr says which rule a line breaks
if(HRIBENCH_HAVE_AVR)
  add_test(NAME freestanding_check
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/freestanding_check_test.sh ${CMAKE_COMMAND}
            ${PROJECT_SOURCE_DIR} ${AVR_GXX} ${CMAKE_BINARY_DIR}/controller/freestanding-stl
            ${CMAKE_CURRENT_BINARY_DIR}/freestanding_check)
endif()
hribench_test(nearest_first_test nearest_first_test.cpp)
hribench_test(ssm_controller_test ssm_controller_test.cpp)
hribench_test(inverse_kinematics_test inverse_kinematics_test.cpp)
hribench_test(potential_field_test potential_field_test.cpp)
