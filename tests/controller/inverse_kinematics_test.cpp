// Inverse kinematics (controller/inverse_kinematics.h) against the simulator's forward
// model: the drives it gives, run through the motor model and the wheel kinematics, must
// move the base at the velocity asked for.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "hribench/controller/inverse_kinematics.h"
#include "hribench/sim/kinematics.h"
#include "hribench/sim/motor_model.h"

namespace hribench::controller {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The base velocity (mm/s, mm/s, mrad/s) the simulator makes of three drives under the
// model's top speed, deadband and wheel radius: sim::wheel_target_mps then body_twist.
sim::Twist forward(const int8_t drive[kNumWheels], const DriveModel& m) {
  const double full_mps = sim::wheel_speed_for_top_speed(m.top_speed_mmps / 1000.0);
  sim::WheelSpeeds w;
  for (int i = 0; i < kNumWheels; ++i) {
    w[i] = sim::wheel_target_mps(drive[i], full_mps, m.deadband_pct);
  }
  const sim::Twist t = sim::body_twist(w, m.wheel_radius_mm / 1000.0);
  return {t[0] * 1000.0, t[1] * 1000.0, t[2] * 1000.0};
}

PlanarVelocity planar(double speed_mmps, double heading_deg, double omega_mradps = 0.0) {
  PlanarVelocity v;
  v.vx_mmps = static_cast<int16_t>(std::lround(speed_mmps * std::cos(heading_deg * kDeg)));
  v.vy_mmps = static_cast<int16_t>(std::lround(speed_mmps * std::sin(heading_deg * kDeg)));
  v.omega_mradps = static_cast<int16_t>(std::lround(omega_mradps));
  return v;
}

TEST(InverseKinematics, TableOnePrimitivesComeOutForTheirHeadings) {
  // at the top speed along a primitive's heading, the wheels are exactly Table I's
  const DriveModel m;
  for (const PrimitiveRow& p : kPrimitives) {
    int8_t d[kNumWheels];
    drives_for_velocity(planar(m.top_speed_mmps, p.heading_deg), m, d);
    for (int i = 0; i < kNumWheels; ++i) EXPECT_EQ(d[i], p.wheel[i] * kFullDrive) << p.name;
  }
}

TEST(InverseKinematics, PrimitiveHeadingAtHalfSpeedStepsOverTheDeadband) {
  // +N (210 deg) at half the top speed: wheels 2 and 3 at half their speed, which past a
  // 20 % deadband is drive 20 + 80 / 2 = 60
  const DriveModel m;
  int8_t d[kNumWheels];
  EXPECT_FALSE(drives_for_velocity(planar(m.top_speed_mmps / 2.0, 210), m, d));
  EXPECT_EQ(d[0], 0);
  EXPECT_EQ(d[1], 60);
  EXPECT_EQ(d[2], -60);
  // and with no deadband, drive 50
  DriveModel linear;
  linear.deadband_pct = 0;
  drives_for_velocity(planar(linear.top_speed_mmps / 2.0, 210), linear, d);
  EXPECT_EQ(d[1], 50);
  EXPECT_EQ(d[2], -50);
}

TEST(InverseKinematics, RestIsZeroDrive) {
  int8_t d[kNumWheels] = {1, 1, 1};
  EXPECT_FALSE(drives_for_velocity(PlanarVelocity{}, DriveModel(), d));
  EXPECT_EQ(d[0], 0);
  EXPECT_EQ(d[1], 0);
  EXPECT_EQ(d[2], 0);
}

// Tolerance of the round trip. A drive is a whole number: a wheel is off by at most half a
// step, h = 0.5 V_w / (100 - D) with V_w = (sqrt3/2) 205 mm/s (1.11 mm/s at D = 20). The
// base's velocity is (2/3) sum d_i v_i and omega = sum v_i / (3R), so vx moves by at most
// (2/3)(1/2 + 1/2 + 1) h, vy by (2/3)(sqrt3/2 + sqrt3/2) h and omega by h / R, plus the
// request's own rounding to whole mm/s or mrad/s (0.5) and 5 % for the fixed point.
struct Tolerance {
  double vx_mmps, vy_mmps, omega_mradps;
};
Tolerance round_trip_tolerance(const DriveModel& m) {
  const double h = 0.5 * std::sqrt(3.0) / 2.0 * m.top_speed_mmps / (100.0 - m.deadband_pct);
  return {1.05 * (4.0 / 3.0 * h) + 0.5, 1.05 * (2.0 / std::sqrt(3.0) * h) + 0.5,
          1.05 * (h / (m.wheel_radius_mm / 1000.0)) + 0.5};
}

TEST(InverseKinematics, RoundTripRecoversReachableVelocities) {
  std::mt19937_64 rng(10);
  std::uniform_real_distribution<double> heading(0.0, 360.0), speed(0.0, 1.0), turn(-0.3, 0.3);
  for (const int deadband : {0, 20, 35}) {
    DriveModel m;
    m.deadband_pct = static_cast<uint8_t>(deadband);
    int checked = 0;
    for (int n = 0; n < 2000; ++n) {
      // the slowest direction reaches (sqrt3/2) top: stay inside it, with some turn
      const double s = speed(rng) * 0.8 * m.top_speed_mmps;
      const PlanarVelocity v = planar(s, heading(rng), turn(rng) * 1000.0 * 0.1);
      int8_t d[kNumWheels];
      if (drives_for_velocity(v, m, d)) continue;  // out of reach: the scaling test below
      const sim::Twist t = forward(d, m);
      const Tolerance tol = round_trip_tolerance(m);  // 1.9, 1.8, 6.3 at D = 20
      EXPECT_NEAR(t[0], v.vx_mmps, tol.vx_mmps) << n;
      EXPECT_NEAR(t[1], v.vy_mmps, tol.vy_mmps) << n;
      EXPECT_NEAR(t[2], v.omega_mradps, tol.omega_mradps) << n;
      ++checked;
    }
    EXPECT_GT(checked, 1900) << "deadband " << deadband;
  }
}

TEST(InverseKinematics, UnreachableVelocityIsScaledDownKeepingItsDirection) {
  const DriveModel m;
  for (int heading = 0; heading < 360; heading += 7) {
    const PlanarVelocity v = planar(3.0 * m.top_speed_mmps, heading);
    int8_t d[kNumWheels];
    ASSERT_TRUE(drives_for_velocity(v, m, d)) << heading;
    // the fastest wheel at full drive
    const int fastest = std::max({std::abs(d[0]), std::abs(d[1]), std::abs(d[2])});
    EXPECT_EQ(fastest, kFullDrive) << heading;
    // moving along the heading asked for, within a degree, at most at the top speed
    const sim::Twist t = forward(d, m);
    const double got_deg = std::atan2(t[1], t[0]) / kDeg;
    EXPECT_NEAR(std::remainder(got_deg - heading, 360.0), 0.0, 1.0) << heading;
    const double speed = std::hypot(t[0], t[1]);
    const double tol = round_trip_tolerance(m).vx_mmps;
    EXPECT_LE(speed, m.top_speed_mmps + tol) << heading;
    EXPECT_GE(speed, std::sqrt(3.0) / 2.0 * m.top_speed_mmps - tol) << heading;
  }
}

TEST(InverseKinematics, ExtremeInputsStayInRange) {
  DriveModel m;
  m.top_speed_mmps = 10000;
  m.wheel_radius_mm = 2000;
  for (const int16_t x : {int16_t{-32768}, int16_t{-1}, int16_t{0}, int16_t{32767}}) {
    for (const int16_t w : {int16_t{-32768}, int16_t{0}, int16_t{32767}}) {
      int8_t d[kNumWheels];
      drives_for_velocity(PlanarVelocity{x, x, w}, m, d);
      for (int i = 0; i < kNumWheels; ++i) {
        EXPECT_LE(std::abs(d[i]), kFullDrive) << x << " " << w;
      }
    }
  }
}

}  // namespace
}  // namespace hribench::controller
