# Tests of the paper reproduction: demo, figures, drive, calibrate, coverage, theory
# (the commands themselves are run in tests/cli).
hribench_test(demo_test demo_test.cpp)
target_include_directories(demo_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
hribench_test(drive_calibration_test drive_calibration_test.cpp)
target_include_directories(drive_calibration_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
hribench_test(coverage_test coverage_test.cpp)
hribench_test(theory_test theory_test.cpp)
