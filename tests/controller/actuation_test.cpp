// The actuation facts the firmware, the native board and firmware-in-the-loop share
// (controller/actuation.h): the drive clamp, the enable duty and its inverse, the servo
// pulse mapping and its inverse, the servo frame timing, and the comparisons of poses,
// parameters and configurations.
#include "hribench/controller/actuation.h"

#include <cstdint>

#include <gtest/gtest.h>

#include "hribench/controller/algorithm.h"
#include "hribench/controller/paper_algorithms.h"
#include "hribench/controller/telemetry.h"

namespace hribench::controller {
namespace {

TEST(ClampDrive, KeepsCommandsInRangeAndLimitsTheRest) {
  EXPECT_EQ(clamp_drive(0), 0);
  EXPECT_EQ(clamp_drive(100), 100);
  EXPECT_EQ(clamp_drive(-100), -100);
  EXPECT_EQ(clamp_drive(37), 37);
  EXPECT_EQ(clamp_drive(101), 100);
  EXPECT_EQ(clamp_drive(127), 100);
  EXPECT_EQ(clamp_drive(-101), -100);
  EXPECT_EQ(clamp_drive(-128), -100);
  EXPECT_EQ(clamp_drive(1000), 100);
}

TEST(EnableDuty, ScalesADriveTo255AndBackForEveryMagnitude) {
  EXPECT_EQ(duty_from_drive(0), 0);
  EXPECT_EQ(duty_from_drive(100), 255);
  // 50 * 2.55 = 127.5 rounds up; 1 * 2.55 rounds to 3
  EXPECT_EQ(duty_from_drive(50), 128);
  EXPECT_EQ(duty_from_drive(1), 3);
  EXPECT_EQ(drive_from_duty(255), 100);
  EXPECT_EQ(drive_from_duty(0), 0);
  // 128 / 2.55 = 50.2
  EXPECT_EQ(drive_from_duty(128), 50);
  for (int m = 0; m <= kFullDrive; ++m) {
    ASSERT_EQ(drive_from_duty(duty_from_drive(static_cast<uint16_t>(m))), m) << "drive " << m;
  }
}

TEST(ServoPulse, SpansTheMg995RangeAndInvertsForEveryDegree) {
  // 0.5 us ticks: 500 us at 0 deg, 1500 us upright, 2500 us at 180 deg
  EXPECT_EQ(servo_pulse_ticks(0), 1000);
  EXPECT_EQ(servo_pulse_ticks(90), 3000);
  EXPECT_EQ(servo_pulse_ticks(180), 5000);
  EXPECT_EQ(servo_pulse_ticks(255), 5000);
  for (int deg = 0; deg <= 180; ++deg) {
    const uint32_t pulse_ns = servo_pulse_ticks(static_cast<uint8_t>(deg)) * 500u;
    ASSERT_EQ(servo_deg_from_pulse_ns(pulse_ns), deg);
    // a pulse measured a few cycles long or short still reads the same angle
    ASSERT_EQ(servo_deg_from_pulse_ns(pulse_ns + 2000), deg);
    ASSERT_EQ(servo_deg_from_pulse_ns(pulse_ns - 2000), deg);
  }
}

TEST(ServoFrame, LatchesAfterTheLongestPulseAndWithinTheFrame) {
  EXPECT_EQ(kServoFrameUs, 20000);  // 50 Hz
  const uint32_t longest_pulse_us = servo_pulse_ticks(180) / 2;
  EXPECT_GT(kServoLatchUs, longest_pulse_us);
  EXPECT_LT(kServoLatchUs, kServoFrameUs);
}

TEST(Comparisons, ArmPoseParamsAndConfigCompareEveryField) {
  EXPECT_TRUE(kArmUpright == (ArmPose{90, 90}));
  EXPECT_TRUE((ArmPose{90, 45}) != (ArmPose{90, 46}));
  EXPECT_TRUE((ArmPose{91, 45}) != (ArmPose{90, 45}));
  EXPECT_FALSE(kArmUpright != kArmUpright);

  const ParamValues base = default_values(kPaperParams);
  EXPECT_TRUE(base == default_values(kPaperParams));
  for (uint8_t i = 0; i < base.count; ++i) {
    ParamValues p = base;
    p.value[i] += 1;
    EXPECT_TRUE(p != base) << "parameter " << int(i);
  }
  ParamValues shorter = base;
  shorter.count = 3;
  EXPECT_TRUE(shorter != base);

  const telemetry::Config d = telemetry::default_config();
  telemetry::Config c = d;
  EXPECT_TRUE(c == d);
  c.algorithm = AlgorithmId::kBaseFirst;
  EXPECT_TRUE(c != d);
  c = d;
  c.params.value[static_cast<uint8_t>(PaperParam::kArmHoldMs)] = 1;
  EXPECT_FALSE(c == d);
}

}  // namespace
}  // namespace hribench::controller
