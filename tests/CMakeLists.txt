# Tests mirror the sources: tests/<library>/ holds the tests of <library>/ (bench/<library>/
# for the bench), tests/cli the command's end-to-end tests. Each folder keeps its own list,
# and its name is a ctest label on each of its tests (ctest -L core; docs/testing.md).
include(GoogleTest)
#
# hribench_test(NAME SOURCES... [SLOW_CASES FILTER]): the cases that the gtest filter FILTER
# names (e.g. "Suite.A*:Suite.B") also carry the label `slow`, which leaves them out of the
# sanitizer pass (scripts/test-all; docs/testing.md, "Labels").
function(hribench_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SLOW_CASES" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE hribench_core hribench_repro hribench_sweep
                                        GTest::gtest_main GTest::gmock)
  target_compile_options(${name} PRIVATE ${HRIBENCH_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  if(NOT arg_SLOW_CASES)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30
      PROPERTIES ENVIRONMENT "HRIBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    return()
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 TEST_FILTER "-${arg_SLOW_CASES}"
    PROPERTIES ENVIRONMENT "HRIBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 TEST_FILTER "${arg_SLOW_CASES}"
    PROPERTIES ENVIRONMENT "HRIBENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}" LABELS slow)
endfunction()

set(HRIBENCH_CHECK_OUTPUTS "${PROJECT_SOURCE_DIR}/../shared/tools/check-outputs" CACHE FILEPATH
    "The output-contract checker (shared/tools/check-outputs)")

# in the sources' order, from the controller up to the command
foreach(folder controller sim core repro sweep search fil lab cli view fuzz)
  add_subdirectory(${folder})
  # every test of the folder, discovered GoogleTest cases included, carries its name
  set_property(DIRECTORY ${folder} PROPERTY LABELS ${folder})
endforeach()
