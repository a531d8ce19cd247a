// The two simulated MG995 servos: pulse widths on their signal lines become servo angles,
// and a pose is known when both pulses of a frame have ended.
#ifndef HRIBENCH_FIL_SERVO_MODEL_H_
#define HRIBENCH_FIL_SERVO_MODEL_H_

#include <array>
#include <cstdint>

#include "hribench/controller/platform.h"

namespace hribench::fil {

/// The arm's two servos (firmware/pins.h: kServoPins), in AVR cycles.
class ServoModel {
 public:
  /// Pulses shorter than this are glitches a servo ignores, ns.
  static constexpr uint64_t kMinPulseNs = 400'000;
  /// Pulses longer than this are glitches a servo ignores, ns.
  static constexpr uint64_t kMaxPulseNs = 2'600'000;

  /// What a signal edge meant.
  enum class Edge {
    kNone,       ///< Nothing to act on: a rise, an unpowered pulse, or half a frame.
    kBadPulse,   ///< A pulse outside kMinPulseNs..kMaxPulseNs, ignored.
    kPoseReady,  ///< Both pulses of a frame ended: pose() holds the angles they carry.
  };

  /// The servos are powered from `cycle` on (the run LED). Only pulses that rise then or
  /// later count: the boot code's pin set-up is not a pulse.
  void power_on(uint64_t cycle);
  /// The signal line of servo `servo` (0 or 1) changed to `high` at `cycle`.
  Edge edge(int servo, bool high, uint64_t cycle);
  /// The pose of the last complete frame; upright before the first.
  controller::ArmPose pose() const { return pose_; }

 private:
  bool powered_ = false;
  uint64_t power_cycle_ = 0;
  std::array<uint64_t, 2> rise_{};
  std::array<bool, 2> high_{};  // a rise was seen and its fall not yet
  std::array<bool, 2> fell_{};  // this frame's pulse has ended
  std::array<uint8_t, 2> deg_{controller::kServoUprightDeg, controller::kServoUprightDeg};
  controller::ArmPose pose_ = controller::kArmUpright;
};

}  // namespace hribench::fil

#endif  // HRIBENCH_FIL_SERVO_MODEL_H_
