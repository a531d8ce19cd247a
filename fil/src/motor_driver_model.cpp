#include "motor_driver_model.h"

#include "hribench/controller/actuation.h"

namespace hribench::fil {
namespace {

namespace ctl = controller;

// ATmega2560 data-space addresses of the Timer4 registers (datasheet, register summary),
// and the COM4x1 bit of each compare output in TCCR4A
constexpr uint16_t kTccr4a = 0xA0;
constexpr uint16_t kOcr4[ctl::kNumWheels] = {0xA8, 0xAA, 0xAC};
constexpr uint8_t kCom4x1[ctl::kNumWheels] = {7, 5, 3};

}  // namespace

MotorDriverModel::Timer4 MotorDriverModel::read_timer4(const uint8_t* data_space) {
  Timer4 t;
  const uint8_t tccr4a = data_space[kTccr4a];
  for (int m = 0; m < ctl::kNumWheels; ++m) {
    t.pwm[m] = (tccr4a & (1u << kCom4x1[m])) != 0;
    // 8-bit PWM: the low byte of OCR4x is the duty
    t.duty[m] = data_space[kOcr4[m]];
  }
  return t;
}

std::array<int8_t, ctl::kNumWheels> MotorDriverModel::drive(const Timer4& timer4) const {
  std::array<int8_t, ctl::kNumWheels> drive{};
  for (int m = 0; m < ctl::kNumWheels; ++m) {
    const bool a = level_[input_index(m, kInA)], b = level_[input_index(m, kInB)];
    const int dir = (a && !b) ? 1 : (!a && b) ? -1 : 0;
    int magnitude = level_[input_index(m, kEnable)] ? ctl::kFullDrive : 0;
    if (timer4.pwm[m]) magnitude = ctl::drive_from_duty(timer4.duty[m]);
    drive[m] = static_cast<int8_t>(dir * magnitude);
  }
  return drive;
}

}  // namespace hribench::fil
