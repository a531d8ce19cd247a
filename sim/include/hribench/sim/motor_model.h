// The wheel motor model: which speed a wheel heads for under a drive command. One function,
// used by the world's stepping (world.cpp) and by anything else that needs the target
// speed of a drive (docs/platform.md, "Motor model").
//
// An L293D with a geared DC motor behind it does not turn at low enable duty: the motor's
// static friction and the driver's voltage drop eat the first part of the duty range. Above
// that deadband the speed grows about linearly with duty. The model is exactly that: zero
// speed for |drive| <= deadband, then a straight line that reaches the full-drive speed at
// |drive| = kFullDrive. The lag toward the target is the world's (world.cpp, lag()).
#ifndef HRIBENCH_SIM_MOTOR_MODEL_H_
#define HRIBENCH_SIM_MOTOR_MODEL_H_

#include <cmath>

#include "hribench/controller/platform.h"

namespace hribench::sim {

/// Target linear speed of a wheel, m/s, for a drive command `drive` in
/// [-kFullDrive, kFullDrive] (beyond counts as full), with `full_mps` the wheel speed at
/// full drive and `deadband_pct` the drive magnitude, in [0, kFullDrive), up to which the
/// wheel stands:
///   target = 0                                                  for |drive| <= deadband
///   target = sign(drive) full_mps (|drive| - deadband) / (100 - deadband)  otherwise.
/// Full drive gives exactly the bits of full_mps * drive / kFullDrive (the model without a
/// deadband), so runs that use only 0 and full drive do not depend on the deadband; with a
/// deadband of 0 every whole drive gives those bits.
inline double wheel_target_mps(int drive, double full_mps, double deadband_pct) {
  constexpr double kFull = controller::kFullDrive;
  const double magnitude = std::abs(drive);
  if (magnitude <= deadband_pct) return 0.0;
  // the linear region as an effective drive, exactly kFull at full drive; without a
  // deadband, m * 100 / 100 is exactly m for a whole m
  const double effective =
      magnitude >= kFull ? kFull : (magnitude - deadband_pct) * kFull / (kFull - deadband_pct);
  return std::copysign(full_mps * effective / kFull, static_cast<double>(drive));
}

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_MOTOR_MODEL_H_
