#include "hribench/controller/inverse_kinematics.h"

namespace hribench {
namespace controller {
namespace {

int32_t clamp32(int32_t x, int32_t lo, int32_t hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

}  // namespace

bool drives_for_velocity(const PlanarVelocity& v, const DriveModel& model,
                         int8_t drive[kNumWheels]) {
  const int32_t vx = clamp32(v.vx_mmps, -kMaxPlanarSpeed, kMaxPlanarSpeed);
  const int32_t vy = clamp32(v.vy_mmps, -kMaxPlanarSpeed, kMaxPlanarSpeed);
  const int32_t omega = clamp32(v.omega_mradps, -kMaxPlanarSpeed, kMaxPlanarSpeed);
  const int32_t top = clamp32(model.top_speed_mmps, 1, 10000);
  const int32_t deadband = clamp32(model.deadband_pct, 0, 90);
  const int32_t radius = clamp32(model.wheel_radius_mm, 1, 2000);

  // R w in Q14 mm/s: (R w / 1000) * 16384, split so that no product passes 2^31
  const int32_t rw = radius * omega;  // mm mrad/s, |rw| <= 2e7
  const int32_t rw_q14 = rw / 1000 * kQ14One + rw % 1000 * kQ14One / 1000;

  // wheel speeds |v_i| in Q4 mm/s (1/16 mm/s): |d_i . v + R w| <= 3.1e8 in Q14
  uint32_t speed_q4[kNumWheels];
  bool negative[kNumWheels];
  uint32_t fastest_q4 = 0;
  for (uint8_t i = 0; i < kNumWheels; ++i) {
    const int32_t w_q14 = kWheelDirXQ14[i] * vx + kWheelDirYQ14[i] * vy + rw_q14;
    negative[i] = w_q14 < 0;
    const uint32_t magnitude = static_cast<uint32_t>(negative[i] ? -w_q14 : w_q14);
    speed_q4[i] = (magnitude + 512U) >> 10;
    if (speed_q4[i] > fastest_q4) fastest_q4 = speed_q4[i];
  }

  // full-drive wheel speed V_w = (sqrt3/2) top; a faster wheel sets the common scale
  const uint32_t full_q4 = (static_cast<uint32_t>(top) * 14189U + 512U) >> 10;
  const uint32_t scale_q4 = fastest_q4 > full_q4 ? fastest_q4 : full_q4;
  const uint32_t span = static_cast<uint32_t>(kFullDrive - deadband);
  for (uint8_t i = 0; i < kNumWheels; ++i) {
    // steps above the deadband, rounded: speed / scale of the span (speed <= scale)
    const uint32_t steps = (2U * speed_q4[i] * span + scale_q4) / (2U * scale_q4);
    const int32_t magnitude = steps == 0 ? 0 : deadband + static_cast<int32_t>(steps);
    drive[i] = static_cast<int8_t>(negative[i] ? -magnitude : magnitude);
  }
  return fastest_q4 > full_q4;
}

}  // namespace controller
}  // namespace hribench
