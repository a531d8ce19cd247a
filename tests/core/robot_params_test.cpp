// The algorithm's declared parameters in scenario files (robot.params: and the old robot:
// spellings), --param, and how they reach the run; metrics.safe_distance_m beside them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "hribench/controller/paper_algorithms.h"
#include "hribench/core/robot_params.h"
#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"

namespace hribench::core {
namespace {

using ::testing::HasSubstr;

constexpr const char* kSource = "p.yaml";

/// A scenario whose robot section ends with `robot_tail` (lines of two-space indent).
std::string scenario_with(const std::string& robot_tail, const std::string& rest = "") {
  return "name: p\n"
         "duration_s: 2\n"
         "robot:\n"
         "  start: [0, 0]\n"
         "  algorithm: arm-first\n" +
         robot_tail +
         "humans:\n"
         "  - start: [2, 0]\n" +
         rest;
}

/// The error parsing `text` gives, as "LINE:COL: MESSAGE".
std::string error_of(const std::string& text) {
  try {
    parse_scenario_text(text, kSource);
  } catch (const YamlError& e) {
    return std::to_string(e.line()) + ":" + std::to_string(e.column()) + ": " + e.message();
  }
  return "no error";
}

uint8_t id(controller::PaperParam p) {
  return static_cast<uint8_t>(p);
}

TEST(RobotParams, ParamsSetThePaperParametersByName) {
  const Scenario s = parse_scenario_text(
      scenario_with("  params:\n    safe_distance_mm: 650\n    arm_mapping: paper\n"), kSource);
  const controller::ParamValues v = s.params();
  EXPECT_EQ(v.count, 4);
  EXPECT_EQ(v.value[id(controller::PaperParam::kSafeDistanceMm)], 650);
  EXPECT_EQ(v.value[id(controller::PaperParam::kArmMapping)], 1);
  EXPECT_EQ(v.value[id(controller::PaperParam::kArmHoldMs)], 200);  // default
  // the scoring distance is not the algorithm's threshold
  EXPECT_EQ(s.metrics.safe_distance_m, 0.5);
}

TEST(RobotParams, TheOldKeysAreOtherSpellingsOfTheSameParameters) {
  const Scenario old_keys = parse_scenario_text(
      scenario_with("  safe_distance_m: 0.65\n  arm_hold_s: 0.3\n  arm_mapping: paper\n"), kSource);
  const Scenario new_keys = parse_scenario_text(
      scenario_with("  params: {safe_distance_mm: 650, arm_hold_ms: 300, arm_mapping: paper}\n"),
      kSource);
  EXPECT_EQ(old_keys.params(), new_keys.params());
  EXPECT_TRUE(old_keys.robot == new_keys.robot);
  // the old key sets the threshold only, never the scoring distance
  EXPECT_EQ(old_keys.metrics.safe_distance_m, 0.5);
}

TEST(RobotParams, AnUnknownNameListsTheValidOnesAndGuesses) {
  const std::string e = error_of(scenario_with("  params:\n    safe_distance_m: 0.6\n"));
  EXPECT_THAT(e, HasSubstr("7:5: unknown key 'safe_distance_m' in robot.params of arm-first"));
  EXPECT_THAT(e, HasSubstr("safe_distance_mm, arm_hold_ms, base_hold_ms, arm_mapping"));
  EXPECT_THAT(e, HasSubstr("did you mean 'safe_distance_mm'?"));
}

TEST(RobotParams, OutOfRangeAndMistypedValuesNameTheirPosition) {
  EXPECT_THAT(error_of(scenario_with("  params:\n    safe_distance_mm: 5000\n")),
              HasSubstr("7:23: safe_distance_mm must be in [20, 4000] mm (declared by "
                        "arm-first), got 5000"));
  EXPECT_THAT(error_of(scenario_with("  params:\n    arm_hold_ms: -1\n")),
              HasSubstr("7:18: arm_hold_ms must be in [0, 60000] ms"));
  EXPECT_THAT(error_of(scenario_with("  params:\n    arm_hold_ms: soon\n")),
              HasSubstr("7:18: arm_hold_ms must be a number of ms, got 'soon'"));
  EXPECT_THAT(error_of(scenario_with("  params:\n    arm_hold_ms: \"200\"\n")),
              HasSubstr("7:18: arm_hold_ms must be a number of ms"));
  EXPECT_THAT(error_of(scenario_with("  params:\n    arm_mapping: table2\n")),
              HasSubstr("7:18: unknown arm_mapping 'table2' (expected: geometric, paper)"));
  EXPECT_THAT(error_of(scenario_with("  params: [1, 2]\n")), HasSubstr("6:11:"));
}

TEST(RobotParams, OneParameterInBothSpellingsIsAnError) {
  EXPECT_THAT(
      error_of(scenario_with("  safe_distance_m: 0.5\n  params:\n    safe_distance_mm: 600\n")),
      HasSubstr("8:5: robot.params.safe_distance_mm and robot.safe_distance_m (line 6) "
                "set the same parameter; give one"));
}

TEST(RobotParams, ValuesRoundToTheirUnit) {
  // a sweep's uniform draw gives fractions: the nearest mm, as the old keys always did
  const Scenario s =
      parse_scenario_text(scenario_with("  params: {safe_distance_mm: 612.6}\n"), kSource);
  EXPECT_EQ(s.param("safe_distance_mm"), 613);
  const Scenario t = parse_scenario_text(scenario_with("  safe_distance_m: 0.4532\n"), kSource);
  EXPECT_EQ(t.param("safe_distance_mm"), 453);
}

TEST(RobotParams, MetricsSafeDistanceIsItsOwnKey) {
  const Scenario s =
      parse_scenario_text(scenario_with("", "metrics:\n  safe_distance_m: 0.8\n"), kSource);
  EXPECT_EQ(s.metrics.safe_distance_m, 0.8);
  EXPECT_EQ(s.param("safe_distance_mm"), 500);  // the algorithm still reacts at 0.5 m
  EXPECT_THAT(error_of(scenario_with("", "metrics:\n  safe_distance_m: 5\n")),
              HasSubstr("safe_distance_m must be <= 4"));
  EXPECT_THAT(error_of(scenario_with("", "metrics:\n  safe_distanc_m: 0.5\n")),
              HasSubstr("did you mean 'safe_distance_m'?"));
}

TEST(RobotParams, ParamOverridesReplaceTheFilesValue) {
  Scenario s = parse_scenario_text(scenario_with("  safe_distance_m: 0.4\n"), kSource);
  apply_param_override(s.robot, "safe_distance_mm=700");
  apply_param_override(s.robot, "arm_mapping=paper");
  EXPECT_EQ(s.param("safe_distance_mm"), 700);
  EXPECT_EQ(s.param("arm_mapping"), 1);
  const auto message = [&](const char* text) {
    try {
      apply_param_override(s.robot, text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message("safe_distance=700"),
              HasSubstr("--param: unknown parameter 'safe_distance' of arm-first"));
  EXPECT_THAT(message("safe_distance=700"), HasSubstr("did you mean 'safe_distance_mm'?"));
  EXPECT_THAT(message("safe_distance_mm"), HasSubstr("expected NAME=VALUE"));
  EXPECT_THAT(message("safe_distance_mm=9000"), HasSubstr("must be in [20, 4000] mm"));
  EXPECT_THAT(message("safe_distance_mm=0.5m"), HasSubstr("must be a number of mm"));
  EXPECT_EQ(s.param("safe_distance_mm"), 700);  // a refused override changes nothing
}

TEST(RobotParams, ADifferentThresholdChangesWhenTheArmReacts) {
  // a person walks straight at sensor 1 (bearing 30 deg) at 0.5 m/s: the arm turns when the
  // reading drops below the threshold, so a 0.9 m threshold reacts about 0.8 s before 0.5 m
  const std::string text =
      "name: approach\n"
      "duration_s: 4\n"
      "robot:\n"
      "  start: [0, 0]\n"
      "  algorithm: arm-first\n"
      "humans:\n"
      "  - start: [1.516, 0.875]\n"
      "    path:\n"
      "      - go: [0.26, 0.15]\n"
      "        speed_mps: 0.5\n";
  Scenario near = parse_scenario_text(text, kSource);
  Scenario far = near;
  apply_param_override(far.robot, "safe_distance_mm=900");
  const auto first_arm_s = [](const RunOutput& r) {
    for (const auto& e : r.events) {
      if (e.kind == ActuatorEvent::Kind::kArm) return e.t_us * 1e-6;
    }
    return -1.0;
  };
  const double a = first_arm_s(run_native(near, false)), b = first_arm_s(run_native(far, false));
  ASSERT_GT(a, 0.0);
  ASSERT_GT(b, 0.0);
  EXPECT_NEAR(a - b, 0.8, 0.15);
}

}  // namespace
}  // namespace hribench::core
