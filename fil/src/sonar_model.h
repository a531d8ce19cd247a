// The six simulated HC-SR04 modules: when a trigger pulse fires one, when its echo line
// rises and falls, and whether the echo the firmware measured matches the modelled one.
// The world decides each echo (sim::ping); this model holds the module's timing rules, in
// AVR cycles, so it can be driven by hand in tests.
#ifndef HRIBENCH_FIL_SONAR_MODEL_H_
#define HRIBENCH_FIL_SONAR_MODEL_H_

#include <array>
#include <cstdint>

#include "avr_clock.h"
#include "hribench/controller/platform.h"

namespace hribench::fil {

/// Six HC-SR04 rangers, one echo at a time (the firmware pings them in turn).
class SonarModel {
 public:
  /// Shortest trigger pulse the module answers, cycles: 10 us.
  static constexpr uint64_t kMinTriggerCycles = 10 * kCyclesPerUs;
  /// How far a firmware-measured echo may be from the model's, us. The firmware times the
  /// echo with edge interrupts, and an edge that arrives while another ISR runs (Timer0's
  /// millis tick, the UART's transmit) waits for it; up to about 17 us is seen, a 3 mm step.
  static constexpr int kEchoToleranceUs = 20;

  /// The trigger input of `sensor` (0-based) went high at `cycle`.
  void trigger_rose(int sensor, uint64_t cycle);
  /// The trigger of `sensor` falls at `cycle`: true when the module fires, which it does
  /// when the pulse lasted at least kMinTriggerCycles and no echo is under way.
  bool fires(int sensor, uint64_t cycle) const;
  /// Starts the echo of `sensor` at a trigger's falling edge: the line rises after the
  /// ultrasonic burst (`burst_s`, s) and stays high `echo_us` us. Returns the cycles from
  /// now to the rise; the module is busy until end_echo().
  uint64_t start_echo(int sensor, double burst_s, int64_t echo_us);
  /// How long the echo line of the current echo stays high, cycles.
  uint64_t echo_high_cycles() const { return static_cast<uint64_t>(echo_us_) * kCyclesPerUs; }
  /// The echo line fell: the module is free, and the echo is what the firmware's next
  /// Ping frame for this sensor should report.
  void end_echo();

  /// True from start_echo() to end_echo().
  bool busy() const { return busy_; }
  /// The sensor of the current (or last) echo.
  int echo_sensor() const { return sensor_; }
  /// Whether the echo a firmware Ping frame reports for `sensor` (telemetry echo field)
  /// agrees with the last modelled echo of that sensor: both "no echo", or both echoes
  /// within kEchoToleranceUs.
  bool agrees(int sensor, uint16_t firmware_echo) const;
  /// How far the echo a firmware Ping frame reports for `sensor` is from the last modelled
  /// echo of that sensor, us; -1 when either is "no echo".
  int echo_error_us(int sensor, uint16_t firmware_echo) const;

 private:
  std::array<uint64_t, controller::kNumSensors> trigger_rise_{};
  std::array<uint16_t, controller::kNumSensors> model_echo_{};  // telemetry echo fields
  bool busy_ = false;
  int sensor_ = 0;
  int64_t echo_us_ = 0;
};

}  // namespace hribench::fil

#endif  // HRIBENCH_FIL_SONAR_MODEL_H_
