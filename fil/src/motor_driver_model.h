// The simulated L293D channels of the three wheel motors: the wheel commands that the
// firmware's direction inputs and enables stand for. Direction comes from IN_a/IN_b, the
// magnitude from the enable: its PWM duty when Timer4 drives it, else its level.
#ifndef HRIBENCH_FIL_MOTOR_DRIVER_MODEL_H_
#define HRIBENCH_FIL_MOTOR_DRIVER_MODEL_H_

#include <array>
#include <cstdint>

#include "avr_clock.h"
#include "hribench/controller/platform.h"

namespace hribench::fil {

/// Three L293D channels (firmware/pins.h: kMotorInA, kMotorInB, kMotorEnable).
class MotorDriverModel {
 public:
  /// Pin changes closer together than this are one actuator command, cycles: 20 us.
  /// (set_wheels writes the enables, then all direction inputs at once.)
  static constexpr uint64_t kSettleCycles = 20 * kCyclesPerUs;

  /// The inputs of one channel.
  enum Input : int { kInA = 0, kInB = 1, kEnable = 2 };
  /// Number of inputs watched: three per motor.
  static constexpr int kNumInputs = 3 * controller::kNumWheels;
  /// Index of an input in set_level: 3 * motor + input.
  static constexpr int input_index(int motor, Input input) { return 3 * motor + input; }

  /// Timer4 as the firmware left it: whether compare output m drives enable m with PWM,
  /// and its compare value (the duty, of controller::kEnableDutyTop).
  struct Timer4 {
    std::array<bool, controller::kNumWheels> pwm{};
    std::array<uint8_t, controller::kNumWheels> duty{};
  };
  /// Reads Timer4 (TCCR4A's COM4x1 bits, OCR4A/B/C) from an ATmega2560 data space.
  static Timer4 read_timer4(const uint8_t* data_space);

  /// Input `index` (input_index) changed to `high`.
  void set_level(int index, bool high) { level_[index] = high; }
  /// The wheel commands the inputs stand for, each in [-kFullDrive, kFullDrive]: +1 for
  /// IN_a high and IN_b low, -1 for the reverse, 0 (braked or free) otherwise, times the
  /// enable's magnitude.
  std::array<int8_t, controller::kNumWheels> drive(const Timer4& timer4) const;

 private:
  std::array<bool, kNumInputs> level_{};
};

}  // namespace hribench::fil

#endif  // HRIBENCH_FIL_MOTOR_DRIVER_MODEL_H_
