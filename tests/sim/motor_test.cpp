// Motor spin-up lag against the paper's Table III, and drift-free primitives.
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/controller/platform.h"
#include "hribench/sim/motor_model.h"
#include "hribench/sim/world.h"

namespace hribench::sim {
namespace {

// Drives primitive p at full drive for dt_ms from rest, then stops; returns the state.
WorldState drive(controller::Primitive p, int dt_ms) {
  WorldModel model;
  WorldState s = make_state(model, 1);
  int8_t d[3];
  controller::primitive_drive(p, d);
  for (int i = 0; i < 3; ++i) s.drive[i] = d[i];
  advance(model, s, int64_t{dt_ms} * 1000);
  s.drive = {0, 0, 0};
  advance(model, s, 500'000);  // stop and settle
  return s;
}

TEST(Motor, TableThreeRowsWithinOnePointThreeCentimetres) {
  // Table III of the paper (cm after dt ms at full drive), also in shared/paper/table3.csv
  const std::vector<std::pair<int, double>> rows = {
      {2000, 38},   {2000, 38.5}, {2000, 40},   {2500, 50.5},  {2500, 50},  {2500, 50.5},
      {3000, 59.5}, {3000, 59},   {3000, 59.5}, {5500, 110.5}, {5500, 111}, {5500, 111}};
  for (const auto& [dt_ms, paper_cm] : rows) {
    const WorldState s = drive(controller::Primitive::kPlusN, dt_ms);
    EXPECT_NEAR(s.position.norm() * 100.0, paper_cm, 1.3) << dt_ms << " ms";
  }
}

TEST(Motor, DistanceIsTopSpeedTimesTimeLessTheLag) {
  // first-order lag from rest: d(t) = v (t - tau (1 - exp(-t / tau)))
  const double v = 0.2045, tau = 0.079, t = 1.0;
  const WorldState s = drive(controller::Primitive::kMinusM, 1000);
  EXPECT_NEAR(s.position.norm(), v * (t - tau * (1.0 - std::exp(-t / tau))), 1e-6);
}

TEST(Motor, PurePrimitivesDoNotRotateAndHoldTheirHeading) {
  for (int i = 0; i < controller::kNumPrimitives; ++i) {
    const auto p = static_cast<controller::Primitive>(i);
    const WorldState s = drive(p, 2000);
    EXPECT_EQ(s.heading_rad, 0.0) << controller::kPrimitives[i].name;
    const double heading = std::atan2(s.position.y(), s.position.x()) * 180.0 / std::numbers::pi;
    EXPECT_NEAR(std::remainder(heading - controller::kPrimitives[i].heading_deg, 360.0), 0.0, 1e-9);
  }
}

// the memo of the lag's decay (WorldState::Memo) is keyed by the step and the lag constant:
// steps of changing lengths, with wheels speeding up (spin-up tau) and slowing (spin-down tau)
// in turn, reach the same bits as a state whose memo is wiped before every step
TEST(Motor, LagDecayMemoChangesNoBit) {
  WorldModel model;
  model.platform.spin_down_tau_s = 0.03;
  WorldState kept = make_state(model, 1), wiped = make_state(model, 1);
  const int64_t dts_us[] = {1000, 337, 1000, 1000, 52, 1000, 2500, 1000};
  const std::array<int8_t, 3> drives[] = {{100, -50, 0}, {-30, 80, 100}, {0, 0, -100}};
  int k = 0;
  for (const auto& drive : drives) {
    kept.drive = wiped.drive = drive;
    for (int i = 0; i < 40; ++i, ++k) {
      const int64_t dt_us = dts_us[k % 8];
      wiped.memo = WorldState::Memo{};
      step(model, kept, dt_us);
      step(model, wiped, dt_us);
      for (int w = 0; w < 3; ++w) ASSERT_EQ(kept.wheel_mps[w], wiped.wheel_mps[w]) << k;
      ASSERT_EQ(kept.position, wiped.position) << k;
      ASSERT_EQ(kept.heading_rad, wiped.heading_rad) << k;
    }
  }
  // the spin-ups and slow-downs took place (the base moved about a millimetre in these 0.12 s
  // and turned), and the kept state's memo served them
  EXPECT_GT(kept.position.norm(), 5e-4);
  EXPECT_NE(kept.heading_rad, 0.0);
  EXPECT_TRUE(kept.memo.lag_tau_s == model.platform.spin_up_tau_s ||
              kept.memo.lag_tau_s == model.platform.spin_down_tau_s);
}

TEST(MotorModel, DeadbandThenLinearToFullSpeed) {
  // 20 % deadband, 1 m/s at full drive: (|d| - 20) / 80 of it above the band
  EXPECT_EQ(wheel_target_mps(0, 1.0, 20.0), 0.0);
  EXPECT_EQ(wheel_target_mps(20, 1.0, 20.0), 0.0);
  EXPECT_EQ(wheel_target_mps(-15, 1.0, 20.0), 0.0);
  EXPECT_DOUBLE_EQ(wheel_target_mps(60, 1.0, 20.0), 0.5);
  EXPECT_DOUBLE_EQ(wheel_target_mps(-40, 1.0, 20.0), -0.25);
  EXPECT_DOUBLE_EQ(wheel_target_mps(21, 1.0, 20.0), 1.0 / 80.0);
  EXPECT_EQ(wheel_target_mps(100, 1.0, 20.0), 1.0);
  EXPECT_EQ(wheel_target_mps(-100, 1.0, 20.0), -1.0);
}

TEST(MotorModel, FullDriveGivesTheBitsOfTheModelWithoutDeadband) {
  // the paper's runs only command 0 and +-100: whatever the deadband, the target must be
  // the bits full * d / 100 gave before the model had one
  const double full = wheel_speed_for_top_speed(0.2045);
  for (const double deadband : {0.0, 7.0, 13.5, 20.0, 33.3, 55.0, 90.0}) {
    EXPECT_EQ(wheel_target_mps(100, full, deadband), full * 100 / controller::kFullDrive);
    EXPECT_EQ(wheel_target_mps(-100, full, deadband), full * -100 / controller::kFullDrive);
  }
  // and with no deadband every whole drive keeps them
  for (int d = -100; d <= 100; ++d) {
    EXPECT_EQ(wheel_target_mps(d, full, 0.0), full * d / controller::kFullDrive) << d;
  }
}

// wheel_targets_mps keeps the targets of the drive it last saw (WorldState::Memo): a new
// drive, and a drive back to an earlier one, get their own targets again
TEST(MotorModel, WheelTargetsFollowTheDrive) {
  WorldModel model;
  model.platform.motor_deadband_pct = 10.0;
  WorldState s = make_state(model, 1);
  const double full = wheel_speed_for_top_speed(model.platform.top_speed_mps);
  const std::array<int8_t, 3> drives[] = {{0, 0, 0}, {100, -55, 5}, {-20, 0, 70}, {100, -55, 5}};
  for (const auto& drive : drives) {
    s.drive = drive;
    const WheelSpeeds& got = wheel_targets_mps(model, s);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(got[i], wheel_target_mps(drive[i], full, 10.0)) << i;
  }
  EXPECT_GT(wheel_targets_mps(model, s)[0], 0.0);  // the last drive's full forward wheel
}

TEST(MotorModel, DriveInsideTheDeadbandLeavesTheBaseStanding) {
  WorldModel model;
  model.platform.motor_deadband_pct = 25.0;
  WorldState s = make_state(model, 1);
  s.drive = {0, 25, -25};  // +N at a quarter: inside the band
  advance(model, s, 1'000'000);
  EXPECT_EQ(s.position.norm(), 0.0);
  s.drive = {0, 50, -50};  // at half: a third of the top speed past a 25 % band
  advance(model, s, 2'000'000);
  const double v = model.platform.top_speed_mps / 3.0, tau = model.platform.spin_up_tau_s;
  EXPECT_NEAR(s.position.norm(), v * (2.0 - tau * (1.0 - std::exp(-2.0 / tau))), 1e-6);
}

TEST(Motor, OneWheelAloneTurnsTheBase) {
  // a single wheel has R w = v_i / 3 of rotation: the base must turn, a check that the
  // zero rotation above is not a model that cannot rotate
  WorldModel model;
  WorldState s = make_state(model, 1);
  s.drive = {100, 0, 0};
  advance(model, s, 1'000'000);
  EXPECT_GT(std::abs(s.heading_rad), 0.1);
}

}  // namespace
}  // namespace hribench::sim

namespace hribench::sim {
namespace {

TEST(Obstacles, BaseDrivenIntoAWallStopsAtItsSurface) {
  WorldModel model;
  model.obstacles.push_back({{-2.0, 0.5}, {2.0, 0.6}});  // wall 0.25 m beyond the rim, +y
  WorldState s = make_state(model, 1);
  int8_t d[3];
  controller::primitive_drive(controller::Primitive::kMinusM, d);  // heading 90 deg: +y
  for (int i = 0; i < 3; ++i) s.drive[i] = d[i];
  bool blocked = false;
  for (int i = 0; i < 3000; ++i) {
    advance(model, s, 1000);
    EXPECT_GE(distance_to_box(model.obstacles[0], s.position), model.platform.base_radius_m);
    blocked = blocked || s.blocked;
  }
  EXPECT_TRUE(blocked);
  EXPECT_NEAR(s.position.y(), 0.25, 0.001);  // stopped within one step of the wall
}

}  // namespace
}  // namespace hribench::sim
