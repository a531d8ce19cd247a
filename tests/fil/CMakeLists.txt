# Tests of the telemetry protocol, the firmware build and firmware-in-the-loop runs.
hribench_test(telemetry_test telemetry_test.cpp)

if(NOT HRIBENCH_HAVE_FIL)
  message(STATUS "hribench: firmware-in-the-loop tests skipped (no firmware or libsimavr)")
  return()
endif()

# the FIL tests run the firmware ELF this build makes
foreach(t fil_runner_test fil_referee_test)
  hribench_test(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE hribench_fil)
  target_compile_definitions(${t} PRIVATE HRIBENCH_FIRMWARE_ELF="${HRIBENCH_FIRMWARE_ELF}"
                                          HRIBENCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  add_dependencies(${t} firmware)
endforeach()

# the command: good input writes a run directory that keeps the output contract, bad input
# exits non-zero and writes nothing
add_test(NAME fil_command_outputs_and_bad_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fil_command_test.sh $<TARGET_FILE:hribench>
          ${HRIBENCH_FIRMWARE_ELF} ${PROJECT_SOURCE_DIR}/scenarios ${HRIBENCH_CHECK_OUTPUTS}
          ${CMAKE_CURRENT_BINARY_DIR}/fil_command_runs)
