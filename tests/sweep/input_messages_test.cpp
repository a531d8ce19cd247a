// The same mistake in a scenario file and in a sweep file reads the same: both loaders
// report through the strict YAML layer (core/strict_yaml.h), so a wrong type, a value out
// of range, an unknown key or algorithm gives one message form, "FILE:LINE:COLUMN: ...".
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/sweep/expansion.h"
#include "test_support.h"

namespace hribench {
namespace {

constexpr const char* kScenario =
    "name: s\n"
    "duration_s: 5\n"
    "robot: {start: [0, 0], algorithm: arm-first}\n"
    "humans: [{start: [1, 0]}]\n";

constexpr const char* kSweep =
    "name: t\n"
    "base: ../scenarios/paper-s1.yaml\n";

/// what() of the error that loading `text` as a scenario throws.
std::string scenario_error(const std::string& text) {
  try {
    core::parse_scenario_text(text, "s.yaml");
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

/// what() of the error that loading and expanding `text` as a sweep throws.
std::string sweep_error(const std::string& text) {
  try {
    sweep::expand_sweep(
        sweep::parse_sweep(YAML::Load(text), "t.yaml", test_support::source_dir() / "sweeps"));
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(InputMessages, AWordWhereACountGoes) {
  EXPECT_EQ(scenario_error(std::string(kScenario) + "seed: many\n"),
            "s.yaml:5:7: seed must be a non-negative integer, got 'many'");
  EXPECT_EQ(sweep_error(std::string(kSweep) + "seed: many\n"),
            "t.yaml:3:7: seed must be a non-negative integer, got 'many'");
}

TEST(InputMessages, AQuotedNumber) {
  EXPECT_EQ(scenario_error(std::string(kScenario) + "log_period_s: \"0.1\"\n"),
            "s.yaml:5:15: log_period_s must be a number, got the string \"0.1\"");
  EXPECT_EQ(sweep_error(std::string(kSweep) +
                        "vary:\n  humans[0].start: {around: [1, 0], radius_m: \"0.1\"}\n"),
            "t.yaml:4:47: radius_m must be a number, got the string \"0.1\"");
}

TEST(InputMessages, AValueOutOfRange) {
  EXPECT_EQ(scenario_error("name: s\nduration_s: 5\nrobot: {start: [0, 0], algorithm: arm-first}\n"
                           "humans: [{start: [1, 0], radius_m: 0}]\n"),
            "s.yaml:4:36: radius_m must be >= 0.05, got 0 (valid: [0.05, 2] m: from a child's "
            "leg (5 cm) to a person with a trolley (2 m))");
  EXPECT_EQ(sweep_error(std::string(kSweep) +
                        "vary:\n  humans[0].start: {around: [1, 0], radius_m: 0}\n"),
            "t.yaml:4:47: radius_m must be > 0, got 0");
  // a count below its bound reads like a number below its range
  EXPECT_EQ(sweep_error(std::string(kSweep) + "runs_per_point: 0\n"),
            "t.yaml:3:17: runs_per_point must be >= 1, got 0");
}

TEST(InputMessages, AnUnknownKey) {
  EXPECT_EQ(scenario_error(std::string(kScenario) + "sed: 3\n"),
            "s.yaml:5:1: unknown key 'sed' in the scenario (expected: name, duration_s, seed, "
            "log_period_s, people_rate_hz, robot, humans, obstacles, sensors, platform, ssm, "
            "metrics, faults); did "
            "you "
            "mean 'seed'?");
  EXPECT_EQ(sweep_error(std::string(kSweep) + "sed: 3\n"),
            "t.yaml:3:1: unknown key 'sed' in the sweep (expected: name, base, scenario, "
            "algorithms, baseline, runs_per_point, seed, vary, expanded); did you mean 'seed'?");
}

TEST(InputMessages, AnUnknownAlgorithm) {
  EXPECT_EQ(scenario_error("name: s\nduration_s: 5\nrobot: {start: [0, 0], algorithm: arm-frist}\n"
                           "humans: [{start: [1, 0]}]\n"),
            "s.yaml:3:35: unknown algorithm 'arm-frist' (expected: arm-first, base-first, "
            "nearest-first, ssm, "
            "potential-field); did "
            "you mean 'arm-first'?");
  EXPECT_EQ(sweep_error(std::string(kSweep) + "algorithms: [base-first, arm-frist]\n"),
            "t.yaml:3:26: unknown algorithm 'arm-frist' (expected: arm-first, base-first, "
            "nearest-first, ssm, "
            "potential-field); did "
            "you mean 'arm-first'?");
}

TEST(InputMessages, ABaselineThatIsNotOneOfTheAlgorithms) {
  EXPECT_EQ(sweep_error(std::string(kSweep) + "algorithms: [arm-first]\nbaseline: base-first\n"),
            "t.yaml:4:11: baseline 'base-first' is not one of the sweep's algorithms (arm-first)");
  EXPECT_EQ(sweep_error(std::string(kSweep) + "baseline: arm-frist\n"),
            "t.yaml:3:11: unknown algorithm 'arm-frist' (expected: arm-first, base-first, "
            "nearest-first, ssm, "
            "potential-field); did "
            "you mean 'arm-first'?");
}

TEST(InputMessages, AVaryValueGivenAsABareListSaysTheFix) {
  EXPECT_EQ(sweep_error(std::string(kSweep) + "vary:\n  humans[0].radius_m: [0.1, 0.2]\n"),
            "t.yaml:4:23: vary 'humans[0].radius_m' must be a map, got a list of 2; for these "
            "values as grid points, write {grid: [...]}");
}

TEST(InputMessages, ADuplicateKey) {
  EXPECT_EQ(scenario_error(std::string(kScenario) + "seed: 1\nseed: 2\n"),
            "s.yaml:6:1: duplicate key 'seed' in the scenario (first at line 5)");
  EXPECT_EQ(sweep_error(std::string(kSweep) + "seed: 1\nseed: 2\n"),
            "t.yaml:4:1: duplicate key 'seed' in the sweep (first at line 3)");
}

TEST(InputMessages, AnInvalidName) {
  EXPECT_EQ(scenario_error("name: a b\nduration_s: 5\n"
                           "robot: {start: [0, 0], algorithm: arm-first}\n"
                           "humans: [{start: [1, 0]}]\n"),
            "s.yaml:1:7: name must be 1 to 128 of the characters A-Z a-z 0-9 . _ - (it names "
            "output directories), got 'a b'");
  EXPECT_EQ(sweep_error("name: a b\nbase: ../scenarios/paper-s1.yaml\n"),
            "t.yaml:1:7: name must be 1 to 128 of the characters A-Z a-z 0-9 . _ - (it names "
            "output directories), got 'a b'");
}

}  // namespace
}  // namespace hribench
