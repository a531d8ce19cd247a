# Tests of the firmware build, the peripheral models and firmware-in-the-loop runs (the fil
# command is run in tests/cli).

# the peripheral models, driven by hand: no ELF, no simavr
foreach(t motor_driver_model_test servo_model_test sonar_model_test uart_model_test)
  hribench_test(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE hribench_fil_models)
endforeach()

if(NOT HRIBENCH_HAVE_FIL)
  message(STATUS "hribench: firmware-in-the-loop tests skipped (no firmware or libsimavr)")
  return()
endif()

# the FIL tests run the firmware ELF this build makes
foreach(t fil_runner_test fil_referee_test fil_faults_test fil_params_test fil_mcu_faults_test
          fil_costs_test)
  hribench_test(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE hribench_fil)
  target_compile_definitions(${t} PRIVATE HRIBENCH_FIRMWARE_ELF="${HRIBENCH_FIRMWARE_ELF}"
                                          HRIBENCH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  # (a prebuilt ELF, HRIBENCH_PREBUILT_FIRMWARE_ELF, has no target here)
  if(TARGET firmware)
    add_dependencies(${t} firmware)
  endif()
endforeach()

# fil --pty's link, with the test as the program on the other end (no ELF needed)
hribench_test(pty_link_test pty_link_test.cpp)
target_link_libraries(pty_link_test PRIVATE hribench_fil)

# the firmware's size guard: the real ELF fits the ATmega2560, and the same check fails
# when the limits are set below its size
find_program(HRIBENCH_AVR_SIZE_TEST avr-size)
foreach(limits "fits;-DFLASH_LIMIT=253952;-DRAM_LIMIT=8192;"
               "flash_too_small;-DFLASH_LIMIT=4096;-DRAM_LIMIT=8192;needs [0-9]+ bytes of flash"
               "ram_too_small;-DFLASH_LIMIT=253952;-DRAM_LIMIT=256;needs [0-9]+ bytes of RAM")
  list(GET limits 0 name)
  list(GET limits 1 flash)
  list(GET limits 2 ram)
  list(GET limits 3 failure)
  add_test(NAME firmware_size_check_${name}
    COMMAND ${CMAKE_COMMAND} -DAVR_SIZE=${HRIBENCH_AVR_SIZE_TEST} -DELF=${HRIBENCH_FIRMWARE_ELF}
            ${flash} ${ram} -P ${PROJECT_SOURCE_DIR}/firmware/mega2560/check_size.cmake)
  if(failure)
    # the check must fail, and for the right reason (its fatal message)
    set_tests_properties(firmware_size_check_${name} PROPERTIES
                         PASS_REGULAR_EXPRESSION "${failure}")
  endif()
endforeach()
