// Base kinematics: Table I headings and speeds, and the wheel model's inverse.
#include "hribench/sim/kinematics.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hribench/controller/platform.h"

namespace hribench::sim {
namespace {

using controller::kPrimitives;
constexpr double kR = 0.20;

TEST(Kinematics, EveryPrimitiveMovesAlongItsTableHeadingAtTwoOverRootThreeWheelSpeed) {
  for (const auto& p : kPrimitives) {
    const WheelSpeeds w(p.wheel[0], p.wheel[1], p.wheel[2]);  // 1 m/s per wheel
    const Twist t = body_twist(w, kR);
    const double heading_deg = std::atan2(t[1], t[0]) * 180.0 / std::numbers::pi;
    EXPECT_NEAR(std::remainder(heading_deg - p.heading_deg, 360.0), 0.0, 1e-9) << p.name;
    EXPECT_NEAR(std::hypot(t[0], t[1]), 2.0 / std::sqrt(3.0), 1e-12) << p.name;
    EXPECT_EQ(t[2], 0.0) << p.name << " must not rotate";
  }
}

TEST(Kinematics, OppositePrimitivesArePairs) {
  // +N/-N, -M/+M, +L/-L are table neighbours and drive opposite ways
  for (int i = 0; i < 6; i += 2) {
    EXPECT_EQ(std::abs(kPrimitives[i].heading_deg - kPrimitives[i + 1].heading_deg), 180);
  }
}

TEST(Kinematics, InverseUndoesTheWheelModel) {
  for (const Twist& twist : {Twist(0.2, 0.0, 0.0), Twist(-0.1, 0.15, 0.0), Twist(0.05, -0.02, 0.7),
                             Twist(0.0, 0.0, -1.3)}) {
    const Twist back = body_twist(wheel_speeds(twist, kR), kR);
    EXPECT_NEAR((back - twist).norm(), 0.0, 1e-12);
  }
}

TEST(Kinematics, PaperEquationOnePrintedWithOneThirdHalvesTheTranslation) {
  // the paper's eq. (1) with 1/3 on the translation rows is not the inverse: it returns half
  const Twist twist(0.2, 0.1, 0.0);
  const Twist printed = paper_eq1_twist(wheel_speeds(twist, kR), kR);
  EXPECT_GT((printed - twist).norm(), 0.1);
  EXPECT_NEAR(printed[0], twist[0] / 2.0, 1e-12);
  EXPECT_NEAR(printed[1], twist[1] / 2.0, 1e-12);
}

TEST(Kinematics, FullDriveOnAPrimitiveGivesTopSpeed) {
  const double v_wheel = wheel_speed_for_top_speed(0.2045);
  const auto& p = kPrimitives[0];
  const Twist t = body_twist(WheelSpeeds(p.wheel[0], p.wheel[1], p.wheel[2]) * v_wheel, kR);
  EXPECT_NEAR(std::hypot(t[0], t[1]), 0.2045, 1e-12);
}

}  // namespace
}  // namespace hribench::sim
