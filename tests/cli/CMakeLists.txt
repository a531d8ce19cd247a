# The hribench command end to end, as a user runs it: exit status, what it prints and the
# files it writes.

# every shipped scenario, both algorithms, against the output contract checker
add_test(NAME scenarios_keep_output_contract
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_scenarios.sh $<TARGET_FILE:hribench>
          ${PROJECT_SOURCE_DIR}/scenarios ${HRIBENCH_CHECK_OUTPUTS} ${CMAKE_CURRENT_BINARY_DIR}/scenario_runs)
set_tests_properties(scenarios_keep_output_contract PROPERTIES SKIP_RETURN_CODE 77)

# run --adaptive-step: same events and trace as the reference step, output contract kept
add_test(NAME run_adaptive_step_keeps_events_and_trace
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/adaptive_step_test.sh $<TARGET_FILE:hribench>
          ${PROJECT_SOURCE_DIR}/scenarios ${HRIBENCH_CHECK_OUTPUTS} ${CMAKE_CURRENT_BINARY_DIR}/adaptive_step_runs)

# the reproduction commands: demo, figures, drive, calibrate, coverage, theory
hribench_test(repro_cli_test repro_cli_test.cpp)
target_compile_definitions(repro_cli_test PRIVATE HRIBENCH_EXE="$<TARGET_FILE:hribench>")
add_dependencies(repro_cli_test hribench)

# compare: two simulated runs, a run against itself, a run without ground truth, bad input
hribench_test(compare_cli_test compare_cli_test.cpp)
target_compile_definitions(compare_cli_test PRIVATE HRIBENCH_EXE="$<TARGET_FILE:hribench>")
add_dependencies(compare_cli_test hribench)

# flash without a board: the avrdude line, ports, and avrdude failing on a pseudo-terminal
hribench_test(flash_cli_test flash_cli_test.cpp)
target_compile_definitions(flash_cli_test PRIVATE HRIBENCH_EXE="$<TARGET_FILE:hribench>")
target_link_libraries(flash_cli_test PRIVATE hribench_lab)
add_dependencies(flash_cli_test hribench)

# sweep: kill and resume (slow under the sanitizers: docs/testing.md, "Labels"), bad input
hribench_test(sweep_cli_test sweep_cli_test.cpp SLOW_CASES
  "SweepCli.KilledSweepKeepsWholeRowsAndResumesToTheSameResults:SweepCli.InterruptedSweepSaysHowToResumeAndDoes")
target_compile_definitions(sweep_cli_test PRIVATE HRIBENCH_BINARY="$<TARGET_FILE:hribench>")
add_dependencies(sweep_cli_test hribench)

# a single-node Slurm on localhost runs the sweep as a job array (needs slurmctld, slurmd,
# slurm-client and munge; fails rather than skips without them)
add_test(NAME slurm_job_array_matches_unsharded_sweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:hribench>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_job_array_matches_unsharded_sweep PROPERTIES
  TIMEOUT 240 RUN_SERIAL TRUE LABELS slurm)

# fil: good input writes a run directory that keeps the output contract, bad input exits
# non-zero and writes nothing (only when the firmware and simavr are built)
if(HRIBENCH_HAVE_FIL)
  add_test(NAME fil_command_outputs_and_bad_input
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fil_command_test.sh $<TARGET_FILE:hribench>
            ${HRIBENCH_FIRMWARE_ELF} ${PROJECT_SOURCE_DIR}/scenarios ${HRIBENCH_CHECK_OUTPUTS}
            ${CMAKE_CURRENT_BINARY_DIR}/fil_command_runs)
  # record and replay from `fil --pty`, held to the FIL run's own outputs (docs/lab.md)
  add_test(NAME lab_record_replay_from_fil_pty
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lab_record_test.sh $<TARGET_FILE:hribench>
            ${HRIBENCH_FIRMWARE_ELF} ${PROJECT_SOURCE_DIR}/scenarios ${HRIBENCH_CHECK_OUTPUTS}
            ${CMAKE_CURRENT_BINARY_DIR}/lab_record_runs)
  # slow: three real-time fil --pty sessions, minutes under the sanitizers (docs/testing.md)
  set_tests_properties(lab_record_replay_from_fil_pty PROPERTIES TIMEOUT 180 LABELS slow)
endif()

# the golden record: every shipped scenario under both algorithms, byte for byte, against
# golden/runs.csv (docs/testing.md says when to refresh it with scripts/refresh-golden)
add_test(NAME golden_runs_match_the_record
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh check $<TARGET_FILE:hribench>
          ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_SOURCE_DIR}/golden/runs.csv
          ${CMAKE_CURRENT_BINARY_DIR}/golden_runs)
# and the check fails when it must: altered hash, changed byte, new or removed scenario
add_test(NAME golden_check_catches_every_change
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden_selftest.sh ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh
          ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_SOURCE_DIR}/golden/runs.csv
          ${CMAKE_CURRENT_BINARY_DIR}/golden_selftest)

# bad input of every kind: one message form, exit status 2, nothing written
hribench_test(input_errors_cli_test input_errors_cli_test.cpp)
target_compile_definitions(input_errors_cli_test PRIVATE HRIBENCH_EXE="$<TARGET_FILE:hribench>")
add_dependencies(input_errors_cli_test hribench)

# sweep --replays and merge --replays: the worst runs re-run, replayed and linked
hribench_test(sweep_replays_cli_test sweep_replays_cli_test.cpp)
target_compile_definitions(sweep_replays_cli_test PRIVATE HRIBENCH_BINARY="$<TARGET_FILE:hribench>")
add_dependencies(sweep_replays_cli_test hribench)

# a hostile environment: runs killed at random instants, folders that cannot be written
# (a file in the way, ulimit -f, a full tmpfs when root may mount one), stdout on
# /dev/full, two sweeps on one --out
# (the two that run the 1,500-run sweep whole are slow under the sanitizers: docs/testing.md)
hribench_test(hostile_env_cli_test hostile_env_cli_test.cpp SLOW_CASES
  "HostileEnvCli.TwoSweepsOnOneOutTheSecondRefusesNamingTheFirst:HostileEnvCli.TheLockOfAKilledSweepDoesNotBlock")
target_compile_definitions(hostile_env_cli_test PRIVATE HRIBENCH_EXE="$<TARGET_FILE:hribench>")
add_dependencies(hostile_env_cli_test hribench)

# search: bad input, worst.yaml runs as is, the output checker on its run directories, and
# kill -9 then resume to the same files
add_test(NAME search_cli_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/search_cli_test.sh $<TARGET_FILE:hribench>
          ${PROJECT_SOURCE_DIR} ${HRIBENCH_CHECK_OUTPUTS} ${CMAKE_CURRENT_BINARY_DIR}/search_cli)
set_tests_properties(search_cli_end_to_end PROPERTIES SKIP_RETURN_CODE 77)

# declared parameters as a user meets them: `algorithms` (text and --json), --param on run
# (output contract checked), and bad parameters in a file or on the command line
hribench_test(params_cli_test params_cli_test.cpp)
target_compile_definitions(params_cli_test PRIVATE HRIBENCH_EXE="$<TARGET_FILE:hribench>"
                                                   HRIBENCH_CHECKER="${HRIBENCH_CHECK_OUTPUTS}")
add_dependencies(params_cli_test hribench)

# an algorithm from outside the tree (examples/my-algorithm): listed, run natively, in FIL
# and in a sweep, by a hribench and a firmware built with it. They are built here, beside
# the suite, by the same registry a -DHRIBENCH_USER_ALGORITHMS build uses: only the few
# files that include the algorithm list are compiled again (cli/CMakeLists.txt,
# hribench_variant), and the firmware is a second firmware project. The test also
# configures (without building) a tree with -DHRIBENCH_USER_ALGORITHMS, as a user would.
set(example_dir ${CMAKE_CURRENT_BINARY_DIR}/user_algorithm)
hribench_variant(hribench_with_example examples/my-algorithm ${example_dir})
set(example_elf "")
# (not when this build directory runs another one's firmware: HRIBENCH_PREBUILT_FIRMWARE_ELF)
if(HRIBENCH_HAVE_FIL AND COMMAND hribench_firmware)
  hribench_firmware(firmware_with_example ${example_dir}/firmware
                    ${PROJECT_SOURCE_DIR}/examples/my-algorithm)
  set(example_elf ${example_dir}/firmware/hribench-firmware.elf)
endif()
add_test(NAME user_algorithm_native_fil_sweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/user_algorithm_test.sh ${PROJECT_SOURCE_DIR}
          "${HRIBENCH_CHECK_OUTPUTS}" ${example_dir}/work
          $<TARGET_FILE:hribench_with_example> "${example_elf}")
set_tests_properties(user_algorithm_native_fil_sweep PROPERTIES TIMEOUT 300)
# scripts/league on a tiny variant of sweeps/league.yaml: every algorithm of the sweep is
# in the page's ranked table, its paired differences and the per-scenario table
add_test(NAME league_script_lists_every_algorithm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/league_test.sh $<TARGET_FILE:hribench>
          ${PROJECT_SOURCE_DIR} ${HRIBENCH_CHECK_OUTPUTS} ${CMAKE_CURRENT_BINARY_DIR}/league)
