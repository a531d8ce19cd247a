#include "servo_model.h"

#include "avr_clock.h"
#include "hribench/controller/actuation.h"

namespace hribench::fil {

void ServoModel::power_on(uint64_t cycle) {
  powered_ = true;
  power_cycle_ = cycle;
}

ServoModel::Edge ServoModel::edge(int servo, bool high, uint64_t cycle) {
  if (high) {
    rise_[servo] = cycle;
    high_[servo] = true;
    return Edge::kNone;
  }
  // a pulse is a rise and a fall seen while the servos are powered
  if (!high_[servo]) return Edge::kNone;
  high_[servo] = false;
  if (!powered_ || rise_[servo] < power_cycle_) return Edge::kNone;
  const uint64_t width_ns = (cycle - rise_[servo]) * 1000 / kCyclesPerUs;
  if (width_ns < kMinPulseNs || width_ns > kMaxPulseNs) return Edge::kBadPulse;
  deg_[servo] = controller::servo_deg_from_pulse_ns(static_cast<uint32_t>(width_ns));
  fell_[servo] = true;
  // both pulses of a frame start together; the pose is known once both have ended
  if (!fell_[0] || !fell_[1]) return Edge::kNone;
  fell_[0] = fell_[1] = false;
  pose_ = {deg_[0], deg_[1]};
  return Edge::kPoseReady;
}

}  // namespace hribench::fil
