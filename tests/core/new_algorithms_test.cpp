// Whole runs of nearest-first and ssm with outcomes a person can reason about.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "test_support.h"

#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"

namespace hribench::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr controller::AlgorithmId kArmFirst = controller::AlgorithmId::kArmFirst;
const controller::AlgorithmId kNearestFirst = test_support::algorithm_named("nearest-first");
const controller::AlgorithmId kSsm = test_support::algorithm_named("ssm");

// A person standing with `clearance_m` of rim-to-body clearance in front of sensor k.
sim::HumanSpec standing_in_front_of(int k, double clearance_m) {
  sim::HumanSpec h;
  h.start = (0.25 + clearance_m + h.radius_m) * sim::unit(controller::kSensorBearingDeg[k] * kDeg);
  return h;
}

// The first arm event that tilts the arm (not the upright pose of begin()).
controller::ArmPose first_tilt(const RunOutput& r) {
  for (const ActuatorEvent& e : r.events) {
    if (e.kind == ActuatorEvent::Kind::kArm && e.arm != controller::kArmUpright) return e.arm;
  }
  return controller::kArmUpright;
}

TEST(NearestFirstRun, TwoStandingPeopleTheNearerIsAnsweredFirst) {
  // one person 40 cm from sensor 2, one 20 cm from sensor 4: arm-first answers sensor 2
  // (first in sweep order), nearest-first sensor 4 (nearer)
  Scenario s;
  s.name = "two-standing";
  s.duration_s = 2.0;
  s.humans.push_back(standing_in_front_of(1, 0.4));
  s.humans.push_back(standing_in_front_of(3, 0.2));
  s.robot.algorithm = kArmFirst;
  EXPECT_EQ(first_tilt(run_native(s, false)), controller::kArmGeometric[1]);
  s.robot.algorithm = kNearestFirst;
  EXPECT_EQ(first_tilt(run_native(s, false)), controller::kArmGeometric[3]);
}

TEST(SsmRun, PersonStandingInFrontOfAWallDoesNotPinTheRobot) {
  // the robot's back 15 cm from a wall, a person standing 25 cm in front of sensor 1: a
  // controller that only backs away would stop at the wall, inside S_p; ssm leaves sideways
  // and ends beyond the 0.51 m where its margin becomes positive, touching neither
  const Scenario s = parse_scenario_text(R"(
name: ssm-wall
duration_s: 15
robot: {start: [0.0, 0.0], algorithm: ssm}
humans:
  - start: [0.606, 0.35]     # 0.25 m rim + 0.25 m + 0.2 m radius = 0.7 m out at 30 deg
obstacles:
  - box: [[-0.5, -3.0], [-0.4, 3.0]]
)",
                                         "ssm-wall");
  const RunOutput r = run_native(s, true);
  EXPECT_EQ(r.summary.contacts, 0);
  EXPECT_EQ(r.summary.obstacle_contacts, 0);
  EXPECT_GT(r.trace.back().clearance_m, 0.51);
  EXPECT_GT(r.summary.base_travel_m, 0.3);
}

TEST(SsmRun, AWalkerSlowerThanTheRobotNeverReachesIt) {
  // 0.1 m/s straight at the robot along sensor 1's axis (30 deg: in its cone, not in a
  // gap), against a top speed of 0.2045 m/s: ssm flees at full drive once the margin is
  // gone (about 0.5 m) and keeps the person outside 0.3 m
  Scenario s;
  s.name = "slow-walker";
  s.duration_s = 20.0;
  s.robot.algorithm = kSsm;
  sim::HumanSpec h;
  h.start = 1.5 * sim::unit(30 * kDeg);
  sim::Leg leg;
  leg.target = -5.0 * sim::unit(30 * kDeg);
  leg.speed_mps = 0.1;
  h.path.push_back(leg);
  s.humans.push_back(h);
  const RunOutput r = run_native(s, false);
  EXPECT_EQ(r.summary.contacts, 0);
  EXPECT_GT(r.summary.min_clearance_m, 0.3);
  // and it commanded drives other than full: the speed scaling was used
  bool partial = false;
  for (const ActuatorEvent& e : r.events) {
    if (e.kind != ActuatorEvent::Kind::kBase) continue;
    for (int8_t d : e.drive) partial = partial || (d != 0 && std::abs(d) != 100);
  }
  EXPECT_TRUE(partial);
}

TEST(SsmRun, AWalkerFasterThanTheRobotReachesItWhateverItDoes) {
  // 1.2 m/s against a top speed of 0.2045 m/s: a contact, and the SSM check is violated
  Scenario s;
  s.name = "fast-walker";
  s.duration_s = 6.0;
  s.robot.algorithm = kSsm;
  sim::HumanSpec h;
  h.start = {2.6, 1.5};
  sim::Leg leg;
  leg.target = {-2.6, -1.5};
  leg.speed_mps = 1.2;
  h.path.push_back(leg);
  s.humans.push_back(h);
  const RunOutput r = run_native(s, false);
  EXPECT_GE(r.summary.contacts, 1);
  EXPECT_GT(r.summary.ssm_violation_time_s, 0.0);
}

}  // namespace
}  // namespace hribench::core
