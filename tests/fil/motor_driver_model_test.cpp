// The simulated L293D channels (fil/src/motor_driver_model.h): input levels and Timer4's
// PWM set by hand, as the firmware's set_wheels leaves them, decode to the wheel commands.
#include "motor_driver_model.h"

#include <array>
#include <cstdint>
#include <cstdlib>

#include <gtest/gtest.h>

#include "hribench/controller/actuation.h"

namespace hribench::fil {
namespace {

using M = MotorDriverModel;
namespace ctl = controller;

// What firmware/src/mega_board.cpp set_wheels does with one wheel's command: IN_a high for
// forward, IN_b high for reverse, and the enable at duty_from_drive(|d|) through Timer4's
// PWM, or a plain level when the duty is 0 or full (a stopped wheel is braked: enable high).
void set_wheel_as_firmware(M& motors, M::Timer4& timer4, int m, int8_t drive) {
  const int16_t d = ctl::clamp_drive(drive);
  motors.set_level(M::input_index(m, M::kInA), d > 0);
  motors.set_level(M::input_index(m, M::kInB), d < 0);
  const uint8_t duty =
      d == 0 ? ctl::kEnableDutyTop : ctl::duty_from_drive(static_cast<uint16_t>(std::abs(d)));
  const bool level = duty != 0;
  timer4.pwm[m] = duty != 0 && duty != ctl::kEnableDutyTop;
  timer4.duty[m] = duty;
  motors.set_level(M::input_index(m, M::kEnable), level);
}

TEST(MotorDriverModel, DirectionInputsGiveTheSignAndTheEnableTheMagnitude) {
  M motors;
  const M::Timer4 no_pwm;
  // wheel 0 forward at full (enable high), wheel 1 reverse at full, wheel 2 off
  motors.set_level(M::input_index(0, M::kInA), true);
  motors.set_level(M::input_index(0, M::kEnable), true);
  motors.set_level(M::input_index(1, M::kInB), true);
  motors.set_level(M::input_index(1, M::kEnable), true);
  EXPECT_EQ(motors.drive(no_pwm), (std::array<int8_t, 3>{100, -100, 0}));
  // both inputs high or both low: no drive, whatever the enable
  motors.set_level(M::input_index(0, M::kInB), true);
  motors.set_level(M::input_index(1, M::kInB), false);
  EXPECT_EQ(motors.drive(no_pwm), (std::array<int8_t, 3>{0, 0, 0}));
  // enable low: no drive
  motors.set_level(M::input_index(2, M::kInA), true);
  EXPECT_EQ(motors.drive(no_pwm)[2], 0);
}

TEST(MotorDriverModel, PwmDutyScalesTheDrive) {
  M motors;
  M::Timer4 timer4;
  motors.set_level(M::input_index(1, M::kInB), true);
  timer4.pwm[1] = true;
  timer4.duty[1] = 128;  // 128 / 255 = 50.2 %
  EXPECT_EQ(motors.drive(timer4)[1], -50);
  timer4.duty[1] = 3;
  EXPECT_EQ(motors.drive(timer4)[1], -1);
}

TEST(MotorDriverModel, ReadsTimer4FromTheDataSpace) {
  std::array<uint8_t, 0x100> data{};
  // COM4A1 (bit 7) and COM4C1 (bit 3) set in TCCR4A; OCR4A/B/C low bytes
  data[0xA0] = 0x88;
  data[0xA8] = 10;
  data[0xAA] = 20;
  data[0xAC] = 30;
  const M::Timer4 t = M::read_timer4(data.data());
  EXPECT_EQ(t.pwm, (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(t.duty, (std::array<uint8_t, 3>{10, 20, 30}));
}

TEST(MotorDriverModel, DecodesEveryCommandTheFirmwareCanSet) {
  M motors;
  M::Timer4 timer4;
  for (int d = -128; d <= 127; ++d) {
    for (int m = 0; m < 3; ++m) {
      set_wheel_as_firmware(motors, timer4, m, static_cast<int8_t>(m == 1 ? -d / 2 : d));
    }
    const std::array<int8_t, 3> got = motors.drive(timer4);
    EXPECT_EQ(got[0], ctl::clamp_drive(d)) << "drive " << d;
    EXPECT_EQ(got[1], static_cast<int8_t>(-d / 2)) << "drive " << -d / 2;
    EXPECT_EQ(got[2], ctl::clamp_drive(d)) << "drive " << d;
  }
}

}  // namespace
}  // namespace hribench::fil
