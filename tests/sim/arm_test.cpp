// The arm: Table II, the geometric mapping, the 45.6 deg footprint limit, servo slew.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hribench/controller/platform.h"
#include "hribench/sim/world.h"

namespace hribench::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Arm, TiltLimitIsDerivedFromTheFootprint) {
  // the tip must stay over the 30 cm footprint: 0.21 sin(theta) <= 0.15
  const PlatformSpec p;
  EXPECT_NEAR(p.max_tilt_rad() / kDeg, 45.58, 0.01);
  EXPECT_LE(p.arm_length_m * std::sin(p.max_tilt_rad()), p.footprint_radius_m + 1e-12);
}

TEST(Arm, TableTwoAndGeometricPosesStayWithinTheLimit) {
  const PlatformSpec p;
  for (int k = 0; k < 6; ++k) {
    for (const auto& pose : {controller::kArmTableII[k], controller::kArmGeometric[k]}) {
      EXPECT_LE(arm_tilt_rad(pose.servo1_deg, pose.servo2_deg), p.max_tilt_rad()) << k;
      EXPECT_NEAR(arm_tilt_rad(pose.servo1_deg, pose.servo2_deg) / kDeg, 45.0, 0.6) << k;
    }
  }
}

TEST(Arm, TableTwoIsVerbatim) {
  const int expect[6][2] = {{90, 45}, {90, 135}, {45, 90}, {135, 90}, {90, 135}, {90, 45}};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(controller::kArmTableII[k].servo1_deg, expect[k][0]);
    EXPECT_EQ(controller::kArmTableII[k].servo2_deg, expect[k][1]);
  }
}

TEST(Arm, ServoSensesFollowTableTwoLabels) {
  // servo 1 at 45 tilts left (+y), servo 2 at 45 tilts forward (+x)
  WorldModel model;
  WorldState s = make_state(model, 1);
  s.servo1_deg = 45;
  EXPECT_GT(arm_tip(model, s).y(), 0.1);
  s.servo1_deg = 90;
  s.servo2_deg = 45;
  EXPECT_GT(arm_tip(model, s).x(), 0.1);
}

TEST(Arm, GeometricMappingPointsTheTipStraightAwayFromEachSensor) {
  WorldModel model;
  WorldState s = make_state(model, 1);
  for (int k = 0; k < 6; ++k) {
    const auto pose = controller::kArmGeometric[k];
    s.servo1_deg = pose.servo1_deg;
    s.servo2_deg = pose.servo2_deg;
    const Vec2 tip = arm_tip(model, s);
    const double bearing = std::atan2(tip.y(), tip.x()) / kDeg;
    const double away = controller::kSensorBearingDeg[k] + 180.0;
    EXPECT_NEAR(std::remainder(bearing - away, 360.0), 0.0, 1.5) << "sensor " << k + 1;
    EXPECT_NEAR(tip.norm(), 0.21 * std::sin(45 * kDeg), 0.003);
  }
}

TEST(Arm, ServosSlewAtThreeHundredDegreesPerSecond) {
  WorldModel model;
  WorldState s = make_state(model, 1);
  s.servo1_cmd_deg = 45;
  advance(model, s, 100'000);  // 0.1 s: 30 deg
  EXPECT_NEAR(s.servo1_deg, 60.0, 1e-9);
  advance(model, s, 100'000);  // reaches 45 and holds
  EXPECT_NEAR(s.servo1_deg, 45.0, 1e-9);
}

TEST(Arm, TipIsClampedToTheFootprint) {
  WorldModel model;
  WorldState s = make_state(model, 1);
  s.servo1_deg = 0;  // 90 deg tilt requested
  EXPECT_NEAR(arm_tip(model, s).norm(), 0.15, 1e-9);
}

}  // namespace
}  // namespace hribench::sim
