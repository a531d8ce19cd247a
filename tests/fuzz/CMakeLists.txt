# Fuzz targets (docs/testing.md, "Fuzzing"): one small file per reader, each an
# LLVMFuzzerTestOneInput. With HRIBENCH_FUZZ (clang) each is also a libFuzzer program
# fuzz_NAME; in every build each is replayed by the normal suite over its seed corpus (the
# shipped files it reads) and over regressions/NAME, the crash reproducers the fuzzers
# found, kept so that the defects stay fixed.
set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(fuzz_definitions HRIBENCH_FUZZ_DIR="${fuzz_dir}"
                     HRIBENCH_FUZZ_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/sweeps")

# NAME, then the seed folders of its corpus
set(fuzz_seeds_scenario ${PROJECT_SOURCE_DIR}/scenarios ${fuzz_dir}/seeds/scenario)
set(fuzz_seeds_sweep ${PROJECT_SOURCE_DIR}/sweeps ${PROJECT_SOURCE_DIR}/tests/sweep/data
                     ${fuzz_dir}/seeds/sweep)
set(fuzz_seeds_csv ${PROJECT_SOURCE_DIR}/data ${fuzz_dir}/seeds/csv)
set(fuzz_seeds_results ${fuzz_dir}/seeds/results)
set(fuzz_seeds_telemetry ${fuzz_dir}/seeds/telemetry)
set(HRIBENCH_FUZZ_TARGETS scenario sweep csv results telemetry)

set(fuzz_programs)
foreach(name ${HRIBENCH_FUZZ_TARGETS})
  set(source ${fuzz_dir}/fuzz_${name}.cpp)
  # the replay program, in every build: seeds and reproducers as ordinary tests
  add_executable(fuzz_${name}_replay ${source} replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE hribench_core hribench_sweep)
  target_compile_options(fuzz_${name}_replay PRIVATE ${HRIBENCH_WARNINGS})
  target_compile_definitions(fuzz_${name}_replay PRIVATE ${fuzz_definitions})
  set(regressions ${fuzz_dir}/regressions/${name})
  add_test(NAME fuzz_${name}_replays_seeds_and_regressions
    COMMAND fuzz_${name}_replay ${fuzz_seeds_${name}} ${regressions})
  set_tests_properties(fuzz_${name}_replays_seeds_and_regressions PROPERTIES TIMEOUT 120)
  if(HRIBENCH_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_link_libraries(fuzz_${name} PRIVATE hribench_core hribench_sweep)
    target_compile_options(fuzz_${name} PRIVATE ${HRIBENCH_WARNINGS})
    target_compile_definitions(fuzz_${name} PRIVATE ${fuzz_definitions})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    list(APPEND fuzz_programs fuzz_${name})
    # the seed folders, one per line, for scripts/fuzz
    list(JOIN fuzz_seeds_${name} "\n" seeds_text)
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${name}.seeds "${seeds_text}\n${regressions}\n")
  endif()
endforeach()
if(HRIBENCH_FUZZ)
  add_custom_target(fuzz_targets DEPENDS ${fuzz_programs})
endif()
