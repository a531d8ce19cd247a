// How commands become actuator signals, stated once for the three ports that turn them into
// motion: the firmware programs its timers from these, the native board (bench/core) times
// arm poses with them, and firmware-in-the-loop (fil/) decodes the pins back with the
// inverses. Header-only, freestanding C++14.
#ifndef HRIBENCH_CONTROLLER_ACTUATION_H_
#define HRIBENCH_CONTROLLER_ACTUATION_H_

#include <stdint.h>

#include "hribench/controller/platform.h"

namespace hribench {
namespace controller {

// --- wheels -----------------------------------------------------------------------------

/// A wheel command limited to [-kFullDrive, kFullDrive]. Every port clamps with this before
/// acting, so an out-of-range command means the same thing everywhere. 16 bits wide, as the
/// firmware computes it (any int8_t fits).
// always_inline: inlined late, avr-g++ lays out the branches of MegaBoard::set_wheels
// differently and one path costs a cycle more, which moves firmware-in-the-loop's timings
__attribute__((always_inline)) constexpr int16_t clamp_drive(int16_t drive) {
  if (drive > kFullDrive) drive = kFullDrive;
  if (drive < -kFullDrive) drive = -kFullDrive;
  return drive;
}

/// Full-on PWM duty of an L293D enable input: Timer4's 8-bit fast PWM counts to 255.
constexpr uint8_t kEnableDutyTop = 255;

/// Enable duty for a wheel command's magnitude (0..kFullDrive), rounded:
/// duty = magnitude * 255 / 100. Inverse: drive_from_duty.
constexpr uint8_t duty_from_drive(uint16_t magnitude) {
  return static_cast<uint8_t>((magnitude * kEnableDutyTop + kFullDrive / 2) / kFullDrive);
}

/// Wheel command magnitude (0..kFullDrive) an enable duty stands for, rounded:
/// magnitude = duty * 100 / 255. Inverse of duty_from_drive for every magnitude, since a
/// duty step (1/255) is finer than a drive step (1/100).
constexpr uint8_t drive_from_duty(uint8_t duty) {
  return static_cast<uint8_t>((duty * kFullDrive + kEnableDutyTop / 2) / kEnableDutyTop);
}

// --- arm servos -------------------------------------------------------------------------

/// Servo frame, us: the firmware's Timer1 repeats both pulses at 50 Hz, starting with the
/// run LED (world t = 0), so frames start at whole multiples of it.
constexpr uint16_t kServoFrameUs = 20000;

/// Where in each frame the firmware writes new pulse widths, us: after the longest
/// (2.5 ms) pulse has ended. A pose set before that point rides the next frame, else the one
/// after; the servos know it when that frame's pulse ends (docs/timing.md).
constexpr uint16_t kServoLatchUs = 3000;

/// Servo pulse width for an angle, in 0.5 us timer ticks: 500 us at 0 deg to 2500 us at
/// 180 deg (1500 us upright), the MG995's range; angles above 180 count as 180. The
/// firmware programs these; firmware-in-the-loop inverts them with servo_deg_from_pulse_ns.
constexpr uint16_t servo_pulse_ticks(uint8_t deg) {
  if (deg > 180) deg = 180;
  return static_cast<uint16_t>(1000U + (static_cast<uint16_t>(deg) * 200U + 4U) / 9U);
}

/// Angle commanded by a pulse of `pulse_ns` nanoseconds, rounded to a whole degree and
/// clamped to [0, 180]. Inverse of servo_pulse_ticks for every whole degree.
constexpr uint8_t servo_deg_from_pulse_ns(uint32_t pulse_ns) {
  if (pulse_ns <= 500000UL) return 0;
  if (pulse_ns >= 2500000UL) return 180;
  // (pulse - 500 us) * 180 / 2000 us, rounded
  const uint32_t deg = ((pulse_ns - 500000UL) * 9UL + 50000UL) / 100000UL;
  return deg > 180 ? 180 : static_cast<uint8_t>(deg);
}

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_ACTUATION_H_
