// The board boundary: everything an algorithm may do to or learn from the robot.
//
// The firmware implements Board with real pins, the native simulator with the simulated
// world, and firmware-in-the-loop runs the firmware's implementation on simavr. An
// algorithm sees time only through now_us(); the calls that take time on a real Mega
// (ping_echo_us, wait_ms) block, and the simulator charges that time to the world, so a
// loop's real latency shows up in the results (see docs/timing.md).
#ifndef HRIBENCH_CONTROLLER_BOARD_H_
#define HRIBENCH_CONTROLLER_BOARD_H_

#include <stdint.h>

#include "hribench/controller/platform.h"

namespace hribench {
namespace controller {

/// What an algorithm is doing, reported through Board::report_state for telemetry.
enum class Phase : uint8_t {
  kIdle,      ///< Nobody inside the safe distance on the last sweep.
  kSensing,   ///< A reading inside the safe distance is being answered.
  kArmHold,   ///< Waiting for the arm to reach its reaction angle.
  kBaseHold,  ///< Driving the base away before re-measuring.
};

/// Interface to the robot. All calls are made from the algorithm's loop; none may be
/// called from an interrupt.
class Board {
 public:
  /// Microseconds since start, wrapping at 2^32 (about 71.6 minutes); compare with
  /// differences, never with <.
  virtual uint32_t now_us() = 0;

  /// Fires sensor `sensor` (0-based) and blocks until its echo line falls. Returns the
  /// echo high time in us: about 58 us per cm of range, about 38000 when the module heard
  /// nothing (see echo_to_range_mm), 0 when the echo line never rose.
  virtual uint32_t ping_echo_us(uint8_t sensor) = 0;

  /// Commands the three wheels, each in [-kFullDrive, kFullDrive]; +kFullDrive drives the
  /// wheel along its direction d_i at full speed. Takes effect at once; the motors then
  /// spin up with their own lag.
  virtual void set_wheels(const int8_t drive[kNumWheels]) = 0;

  /// Commands both arm servos. The servos then slew at their own speed.
  virtual void set_arm(ArmPose pose) = 0;

  /// Blocks for `ms` milliseconds while the robot keeps doing what it was told.
  virtual void wait_ms(uint16_t ms) = 0;

  /// False once the host wants the algorithm to return from loop() (end of a simulated
  /// run). Real hardware always runs. Default: true.
  virtual bool running() { return true; }

  /// Optional telemetry of the algorithm's phase and the sensor being answered
  /// (kNumSensors when none). Default: ignored.
  virtual void report_state(Phase phase, uint8_t sensor) {
    (void)phase;
    (void)sensor;
  }

 protected:
  ~Board() = default;
};

/// Echo high time at or above which a reading means "no echo": a 4.00 m target (the
/// HC-SR04's rated range) returns after about 23300 us, the module's no-echo pulse lasts
/// about 38000 us.
constexpr uint32_t kNoEchoThresholdUs = 30000;

/// Range in mm for an echo time, assuming sound at 343.2 m/s (20 deg C), or 0 when the
/// echo means nothing was heard (0, or >= kNoEchoThresholdUs).
/// mm = echo_us * 343.2 / 2 / 1000 = echo_us * 0.1716, in integer math.
inline uint16_t echo_to_range_mm(uint32_t echo_us) {
  if (echo_us == 0 || echo_us >= kNoEchoThresholdUs) return 0;
  return static_cast<uint16_t>((echo_us * 1716UL + 5000UL) / 10000UL);
}

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_BOARD_H_
