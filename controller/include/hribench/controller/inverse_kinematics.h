// Inverse kinematics of the three-wheel omni base: from a desired planar velocity to the
// three wheel drives that produce it, for algorithms that command any drive in
// [-kFullDrive, kFullDrive] rather than the six Table I primitives.
//
// The wheel model is the simulator's (DESIGN.md section 3, sim/kinematics.h): wheel i
// moves at v_i = d_i . v + R w along its direction d_i (platform.h, kWheelDirXQ14). The
// drive that gives a wheel speed inverts the motor model of sim/motor_model.h: 0 for a
// standing wheel, else D + (100 - D) |v_i| / V_w with the sign of v_i, where D is the
// deadband and V_w = (sqrt3/2) top speed the wheel speed at full drive. A velocity no
// drive can reach is scaled down uniformly, keeping its direction, until the fastest wheel
// is at full drive. Integer arithmetic only: the Mega has no FPU, and the host and the
// firmware compute the same drives bit for bit.
#ifndef HRIBENCH_CONTROLLER_INVERSE_KINEMATICS_H_
#define HRIBENCH_CONTROLLER_INVERSE_KINEMATICS_H_

#include <stdint.h>

#include "hribench/controller/platform.h"

namespace hribench {
namespace controller {

/// What the inverse kinematics knows of the base. Defaults: the simulator's platform
/// defaults (docs/platform.md), rounded to the integer units.
struct DriveModel {
  uint16_t top_speed_mmps = 205;   ///< Base speed on a Table I primitive at full drive, mm/s
                                   ///< (0.2045 m/s); [1, 10000].
  uint8_t deadband_pct = 20;       ///< Motor deadband, percent of full drive; [0, 90].
  uint16_t wheel_radius_mm = 200;  ///< Base centre to wheel contact, mm; [1, 2000].
};

/// A velocity of the base in the robot frame (x forward, y left, counter-clockwise turn).
/// Each component is clamped to +-kMaxPlanarSpeed before use.
struct PlanarVelocity {
  int16_t vx_mmps = 0;       ///< Forward, mm/s.
  int16_t vy_mmps = 0;       ///< Left, mm/s.
  int16_t omega_mradps = 0;  ///< Turn rate, mrad/s, counter-clockwise.
};

/// Largest magnitude of each PlanarVelocity component that the arithmetic takes (mm/s or
/// mrad/s); larger ones are clamped to it. Far above any speed of this robot.
constexpr int16_t kMaxPlanarSpeed = 10000;

/// The three drives, each in [-kFullDrive, kFullDrive], that move the base at `v` under
/// `model`, rounded to the nearest whole drive; a wheel whose speed would be under half a
/// drive step above the deadband stands (drive 0). When some wheel would need more than
/// full drive, every wheel speed is scaled by the same factor so that the fastest is at
/// full drive. Returns whether it scaled. Model values outside their ranges are clamped.
bool drives_for_velocity(const PlanarVelocity& v, const DriveModel& model,
                         int8_t drive[kNumWheels]);

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_INVERSE_KINEMATICS_H_
