# Tests mirror the sources: tests/<library>/ holds the tests of <library>/ (bench/<library>/
# for the bench), tests/cli the command's end-to-end tests. Each folder keeps its own list,
# and its name is a ctest label on each of its tests (ctest -L core; docs/testing.md).
include(GoogleTest)
function(hribench_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hribench_core hribench_repro hribench_sweep
                                        GTest::gtest_main GTest::gmock)
  target_compile_options(${name} PRIVATE ${HRIBENCH_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30
    PROPERTIES ENVIRONMENT "HRIBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

set(HRIBENCH_CHECK_OUTPUTS "${PROJECT_SOURCE_DIR}/../shared/tools/check-outputs" CACHE FILEPATH
    "The output-contract checker (shared/tools/check-outputs)")

# in the sources' order, from the controller up to the command
foreach(folder controller sim core repro sweep fil lab cli view)
  add_subdirectory(${folder})
  # every test of the folder, discovered GoogleTest cases included, carries its name
  set_property(DIRECTORY ${folder} PROPERTY LABELS ${folder})
endforeach()
