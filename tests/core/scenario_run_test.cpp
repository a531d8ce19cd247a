// Whole runs with outcomes a person can reason about.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "test_support.h"

#include "hribench/core/run_dir.h"
#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"

namespace hribench::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Scenario base_scenario(controller::AlgorithmId algorithm, double duration_s) {
  Scenario s;
  s.name = "test";
  s.duration_s = duration_s;
  s.robot.algorithm = algorithm;
  return s;
}

// A person standing with `clearance_m` of rim-to-body clearance in front of sensor k.
sim::HumanSpec standing_in_front_of(int k, double clearance_m) {
  sim::HumanSpec h;
  h.start = (0.25 + clearance_m + h.radius_m) * sim::unit(controller::kSensorBearingDeg[k] * kDeg);
  return h;
}

// A person walking from x = from_m on the x axis straight through the robot's start.
sim::HumanSpec walker(double from_m, double speed_mps) {
  sim::HumanSpec h;
  h.start = {from_m, 0.0};
  sim::Leg leg;
  leg.target = {-5.0, 0.0};
  leg.speed_mps = speed_mps;
  h.path.push_back(leg);
  return h;
}

constexpr controller::AlgorithmId kArmFirst = controller::AlgorithmId::kArmFirst;
constexpr controller::AlgorithmId kBaseFirst = controller::AlgorithmId::kBaseFirst;

TEST(ScenarioRun, PersonStandingOutsideTheSafeDistanceCausesNoMotion) {
  for (auto algorithm : {kArmFirst, kBaseFirst}) {
    Scenario s = base_scenario(algorithm, 10.0);
    s.humans.push_back(standing_in_front_of(0, 0.8));
    const RunOutput r = run_native(s, false);
    EXPECT_EQ(r.summary.arm_reactions, 0);
    EXPECT_EQ(r.summary.base_moves, 0);
    EXPECT_EQ(r.summary.base_travel_m, 0.0);
    EXPECT_EQ(r.summary.intrusions, 0);
    EXPECT_GT(r.summary.pings, 100);  // it was looking all along
  }
}

TEST(ScenarioRun, PersonStandingInsideIsAnsweredArmFirstUnderAlgorithmOne) {
  for (int k = 0; k < 6; ++k) {
    Scenario s = base_scenario(kArmFirst, 5.0);
    s.humans.push_back(standing_in_front_of(k, 0.3));
    const RunOutput r = run_native(s, false);
    ASSERT_GE(r.events.size(), 2u) << "sensor " << k + 1;
    EXPECT_EQ(r.events[0].kind, ActuatorEvent::Kind::kArm) << "sensor " << k + 1;
    EXPECT_EQ(r.events[1].kind, ActuatorEvent::Kind::kBase) << "sensor " << k + 1;
    EXPECT_EQ(r.summary.unanswered_intrusions, 0);
    EXPECT_GE(r.summary.min_clearance_m, 0.29);
  }
}

TEST(ScenarioRun, PersonStandingInsideIsAnsweredBaseFirstUnderAlgorithmTwo) {
  for (int k = 0; k < 6; ++k) {
    Scenario s = base_scenario(kBaseFirst, 5.0);
    s.humans.push_back(standing_in_front_of(k, 0.3));
    const RunOutput r = run_native(s, false);
    ASSERT_GE(r.events.size(), 1u) << "sensor " << k + 1;
    EXPECT_EQ(r.events[0].kind, ActuatorEvent::Kind::kBase) << "sensor " << k + 1;
  }
}

TEST(ScenarioRun, BaseMovesStraightAwayFromTheStimulatedSensorAndStopsOnceClear) {
  for (auto algorithm : {kArmFirst, kBaseFirst}) {
    for (int k = 0; k < 6; ++k) {
      Scenario s = base_scenario(algorithm, 5.0);
      s.humans.push_back(standing_in_front_of(k, 0.3));
      const RunOutput r = run_native(s, true);
      // last trace row: robot position
      ASSERT_FALSE(r.trace.empty());
      const double x = r.trace.back().position_m.x(), y = r.trace.back().position_m.y();
      const double moved_deg = std::atan2(y, x) / kDeg;
      const double away_deg = controller::kSensorBearingDeg[k] + 180.0;
      EXPECT_NEAR(std::remainder(moved_deg - away_deg, 360.0), 0.0, 0.01) << "sensor " << k + 1;
      // it escaped to the safe distance and stopped there: once clear, the base rests
      EXPECT_GT(std::hypot(x, y), 0.2) << "sensor " << k + 1;
      EXPECT_LT(std::hypot(x, y), 0.45) << "sensor " << k + 1;
    }
  }
}

TEST(ScenarioRun, WalkerAtOnePointTwoMetresPerSecondReachesTheRobot) {
  // the robot's top speed is 0.2045 m/s: a person six times faster must reach it
  for (auto algorithm : {kArmFirst, kBaseFirst}) {
    Scenario s = base_scenario(algorithm, 8.0);
    s.humans.push_back(walker(3.0, 1.2));
    const RunOutput r = run_native(s, false);
    EXPECT_GE(r.summary.contacts, 1);
    ASSERT_TRUE(r.summary.first_contact_s);
    // no earlier than walking the 2.55 m gap at 1.2 m/s
    EXPECT_GE(*r.summary.first_contact_s, 2.55 / 1.2 - 0.01);
    EXPECT_LT(r.summary.min_clearance_m, 0.0);
  }
}

TEST(ScenarioRun, SlowWalkerAtOneDecimetrePerSecondNeverReachesTheRobot) {
  // at half the robot's top speed the robot always gets away. Walking along sensor 1's
  // axis the person is seen at the safe distance; walking head-on (0 deg, the gap between
  // sensors 1 and 6) only once the body reaches into a cone, about 7 cm from the rim
  for (auto algorithm : {kArmFirst, kBaseFirst}) {
    for (double bearing_deg : {30.0, 0.0}) {
      Scenario s = base_scenario(algorithm, 30.0);
      sim::HumanSpec h = walker(1.5, 0.1);
      h.start = 1.5 * sim::unit(bearing_deg * kDeg);
      h.path[0].target = -5.0 * sim::unit(bearing_deg * kDeg);
      s.humans.push_back(h);
      const RunOutput r = run_native(s, false);
      EXPECT_EQ(r.summary.contacts, 0) << bearing_deg;
      EXPECT_GT(r.summary.min_clearance_m, bearing_deg == 30.0 ? 0.4 : 0.0) << bearing_deg;
      EXPECT_GT(r.summary.base_travel_m, 1.0);  // it had to keep moving away
    }
  }
}

TEST(ScenarioRun, PersonStandingInTheBlindGapBehindIsNeverAnswered) {
  // straight behind (180 deg) lies between the cones of sensors 3 and 4; a body 0.75 m
  // from the centre there reaches into neither, though it is 0.3 m from the rim
  for (auto algorithm : {kArmFirst, kBaseFirst}) {
    Scenario s = base_scenario(algorithm, 10.0);
    sim::HumanSpec h = walker(-2.0, 0.5);
    h.path[0].target = {-0.75, 0.0};  // arrives at t = 2.5 s
    s.humans.push_back(h);
    const RunOutput r = run_native(s, false);
    EXPECT_EQ(r.summary.arm_reactions + r.summary.base_moves, 0);
    EXPECT_EQ(r.summary.unanswered_intrusions, 1);
    EXPECT_NEAR(r.summary.time_unsafe_s, 10.0 - (2.0 - 0.95) / 0.5, 0.01);
    EXPECT_EQ(r.summary.time_unsafe_at_rest_s, r.summary.time_unsafe_s);
    EXPECT_NEAR(r.summary.min_clearance_m, 0.3, 1e-9);
  }
}

TEST(ScenarioRun, SameRunTwiceGivesIdenticalBytes) {
  Scenario s = base_scenario(kBaseFirst, 10.0);
  s.humans.push_back(walker(2.5, 0.6));
  s.sensors.noise_sd_m = 0.02;
  s.sensors.dropout_prob = 0.1;
  const RunOutput a = run_native(s), b = run_native(s);
  EXPECT_EQ(trace_csv(a.trace, a.num_humans), trace_csv(b.trace, b.num_humans));
  EXPECT_EQ(summary_json(a).dump(), summary_json(b).dump());
  s.seed = 2;
  const RunOutput c = run_native(s);
  EXPECT_NE(trace_csv(c.trace, c.num_humans),
            trace_csv(a.trace, a.num_humans));  // and the seed matters
}

TEST(ScenarioRun, SummarySaysTheRunWasNative) {
  Scenario s = base_scenario(kArmFirst, 2.0);
  s.humans.push_back(walker(2.5, 0.6));
  EXPECT_EQ(summary_json(run_native(s)).at("runner"), "native");
}

TEST(ScenarioRun, TraceAndNoTraceScoreTheSame) {
  // under either world step: writing the trace must not change how the world is stepped
  for (const StepMode mode : {StepMode::kReference, StepMode::kAdaptive}) {
    for (auto algorithm : {kArmFirst, kBaseFirst}) {
      Scenario s = base_scenario(algorithm, 10.0);
      s.humans.push_back(walker(2.5, 0.6));
      s.step_mode = mode;
      const RunOutput traced = run_native(s, true), untraced = run_native(s, false);
      EXPECT_EQ(summary_json(traced).dump(), summary_json(untraced).dump());
      EXPECT_EQ(traced.events.size(), untraced.events.size());
    }
  }
}

TEST(ScenarioRun, AdaptiveTraceHasTheReferenceRows) {
  // the rows a long step passes over are read off it: one row per log period as on the
  // grid, each within a millimetre of the reference's (the fidelity bound of the step)
  Scenario s = base_scenario(kBaseFirst, 10.0);
  s.humans.push_back(walker(2.5, 0.6));
  s.step_mode = StepMode::kReference;
  const RunOutput ref = run_native(s, true);
  s.step_mode = StepMode::kAdaptive;
  const RunOutput fast = run_native(s, true);
  ASSERT_EQ(ref.trace.size(), fast.trace.size());
  ASSERT_EQ(ref.trace.size(), 1001u);  // 0 to 10 s every 10 ms
  for (size_t i = 0; i < ref.trace.size(); ++i) {
    const TraceRow &a = ref.trace[i], &b = fast.trace[i];
    ASSERT_EQ(a.t_us, b.t_us);
    EXPECT_LT((a.position_m - b.position_m).norm(), 1e-3) << "row " << i;
    EXPECT_LT((a.people_m[0] - b.people_m[0]).norm(), 1e-3) << "row " << i;
    EXPECT_NEAR(a.clearance_m, b.clearance_m, 1e-3) << "row " << i;
    EXPECT_EQ(a.servo1_deg, b.servo1_deg) << "row " << i;
    EXPECT_EQ(a.reading_m, b.reading_m) << "row " << i;
  }
}

TEST(ScenarioRun, AdaptiveTraceMarginTakesTheReferenceVelocity) {
  // against-wall: the base turns and its wheels lag, so its velocity over the reference's
  // last 1 ms step before a row is not its mean since a long step began. A row's SSM margin
  // takes the former, as the reference's does: within 20 um (the mean moved it by up to
  // 0.2 mm, two of trace.csv's 0.1 mm digits; what is left, some 6 um, is where a board call
  // cut the reference's last step short of a grid step)
  for (auto algorithm : {kArmFirst, kBaseFirst}) {
    Scenario s =
        load_scenario_file((test_support::source_dir() / "scenarios/against-wall.yaml").string());
    s.robot.algorithm = algorithm;
    s.step_mode = StepMode::kReference;
    const RunOutput ref = run_native(s, true);
    s.step_mode = StepMode::kAdaptive;
    const RunOutput fast = run_native(s, true);
    ASSERT_EQ(ref.trace.size(), fast.trace.size());
    for (size_t i = 0; i < ref.trace.size(); ++i) {
      const TraceRow &a = ref.trace[i], &b = fast.trace[i];
      ASSERT_EQ(a.ssm_margin_m.has_value(), b.ssm_margin_m.has_value()) << "row " << i;
      if (a.ssm_margin_m) {
        EXPECT_NEAR(*a.ssm_margin_m, *b.ssm_margin_m, 2e-5) << "row " << i;
      }
    }
  }
}

TEST(ScenarioRun, RobotBackedAgainstAWallMovesAwayFromItAndNeverEntersIt) {
  // the paper's algorithms answer "a human or an object": a wall 5 cm behind the rim is an
  // intrusion on sensors 3 and 4, answered by moving forward, until it is beyond 0.5 m
  for (auto algorithm : {kArmFirst, kBaseFirst}) {
    Scenario s = base_scenario(algorithm, 10.0);
    s.obstacles.push_back({{-0.40, -2.0}, {-0.30, 2.0}});
    s.humans.push_back(standing_in_front_of(0, 3.0));
    const RunOutput r = run_native(s, true);
    ASSERT_FALSE(r.trace.empty());
    const double x = r.trace.back().position_m.x();
    EXPECT_GT(x - 0.25 - (-0.30), 0.45);  // rim to wall, about the safe distance
    EXPECT_GE(r.summary.base_moves, 1);
    EXPECT_EQ(r.summary.contacts, 0);
  }
}

TEST(ScenarioRun, PersonPinningTheRobotToAWallMakesContact) {
  // a wall 5 cm behind, a person walking in along sensor 1's axis at 0.3 m/s: wherever
  // the robot turns it meets the wall or the person
  Scenario s = base_scenario(kBaseFirst, 15.0);
  s.obstacles.push_back({{-0.40, -3.0}, {-0.30, 3.0}});
  s.obstacles.push_back({{-0.40, -0.40}, {3.0, -0.30}});
  sim::HumanSpec h = walker(1.5, 0.3);
  h.path[0].target = {0.0, 0.0};
  s.humans.push_back(h);
  const RunOutput r = run_native(s, false);
  EXPECT_GE(r.summary.contacts, 1);
  EXPECT_GE(r.summary.obstacle_contacts, 1);
}

TEST(ScenarioRun, TraceHasOneRowPerLogPeriodIncludingBothEnds) {
  Scenario s = base_scenario(kArmFirst, 2.0);
  s.humans.push_back(standing_in_front_of(0, 2.0));
  const RunOutput r = run_native(s);
  ASSERT_EQ(r.trace.size(), 201u);
  EXPECT_EQ(r.trace.front().t_us, 0);
  EXPECT_EQ(r.trace.back().t_us, 2'000'000);
}

}  // namespace
}  // namespace hribench::core

namespace hribench::core {
namespace {

// --- potential-field ------------------------------------------------------------------

const controller::AlgorithmId kPotentialField = test_support::algorithm_named("potential-field");

// A person walking from `from_m` out along sensor 1's axis (30 deg) toward the robot's
// start and on through it, at `speed_mps`.
sim::HumanSpec approaching_along_sensor_one(double from_m, double speed_mps) {
  sim::HumanSpec h;
  const sim::Vec2 axis = sim::unit(30.0 * kDeg);
  h.start = from_m * axis;
  sim::Leg leg;
  leg.target = -5.0 * axis;
  leg.speed_mps = speed_mps;
  h.path.push_back(leg);
  return h;
}

TEST(ScenarioRunPotentialField, PersonSlowerThanTheRobotIsKeptAtADistance) {
  // a walker at 0.15 m/s along sensor 1, the robot's top speed 0.2045 m/s: the field backs
  // the base away along 210 deg at the speed that holds the push where it matches the
  // walker's, 0.15 = 2 x push / 0.8 m x 0.2045, i.e. push 0.29 m, a reading of 0.51 m.
  // So the clearance never falls much below half a metre (0.4 m allows for the lag and the
  // sweep), the base travels most of the walker's way, and nobody touches
  Scenario s = base_scenario(kPotentialField, 20.0);
  s.humans.push_back(approaching_along_sensor_one(1.5, 0.15));
  const RunOutput r = run_native(s, true);
  EXPECT_EQ(r.summary.contacts, 0);
  EXPECT_GT(r.summary.min_clearance_m, 0.40);
  EXPECT_LT(r.summary.min_clearance_m, 0.60);  // it let the person come in to the field
  // the walker covers 3 m in 20 s; from 1.5 m out the robot must have backed off about
  // 3 - 1.5 + 0.5 = 2 m of it, along 210 deg
  const TraceRow& last = r.trace.back();
  EXPECT_GT(last.position_m.norm(), 1.5);
  const double heading_deg = std::atan2(last.position_m.y(), last.position_m.x()) / kDeg;
  EXPECT_NEAR(std::remainder(heading_deg - 210.0, 360.0), 0.0, 5.0);
  // and it translated: whole drives leave a trace of turn, under half a degree in 20 s
  EXPECT_LT(std::abs(last.heading_rad), 0.5 * kDeg);
}

TEST(ScenarioRunPotentialField, StandingPersonIsLeftAtTheEdgeOfTheInfluence) {
  // a person standing 0.4 m from sensor 3: the robot backs off (slower as it goes) until the
  // reading is within a drive step of the 0.8 m influence distance, then stops; the person
  // is still (just) inside it, so the arm stays tilted away from them
  Scenario s = base_scenario(kPotentialField, 15.0);
  s.humans.push_back(standing_in_front_of(2, 0.4));
  const RunOutput r = run_native(s, true);
  const TraceRow& last = r.trace.back();
  EXPECT_GT(last.clearance_m, 0.70);
  EXPECT_LT(last.clearance_m, 0.85);
  EXPECT_EQ(last.drive, (std::array<int8_t, 3>{0, 0, 0}));
  EXPECT_TRUE(last.arm_reacting);
  EXPECT_GE(r.summary.min_clearance_m, 0.39);  // it never came closer than it began
}

}  // namespace
}  // namespace hribench::core
