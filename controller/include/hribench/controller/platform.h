// Platform tables of the paper's robot, shared by the simulator and the firmware.
//
// Frame: x forward, y left, angles counter-clockwise from +x (ROS REP 103).
// Sensors and wheels are numbered from 0 in code and from 1 in files and docs.
// Sources: Table I and Table II of the paper (see docs/platform.md) and DESIGN.md section 3.
#ifndef HRIBENCH_CONTROLLER_PLATFORM_H_
#define HRIBENCH_CONTROLLER_PLATFORM_H_

#include <stdint.h>

namespace hribench {
namespace controller {

/// Number of HC-SR04 rangers on the rim.
constexpr uint8_t kNumSensors = 6;
/// Number of omni wheels (and motors).
constexpr uint8_t kNumWheels = 3;
/// Full drive command for one wheel; a wheel command lies in [-kFullDrive, kFullDrive].
constexpr int8_t kFullDrive = 100;

/// Bearing of sensor k (0-based) in the robot frame, degrees: 30 + 60 k.
/// Sensor k faces along the heading of one Table I primitive, so "move away from sensor k"
/// is a single primitive (kAwayFromSensor).
constexpr int16_t kSensorBearingDeg[kNumSensors] = {30, 90, 150, 210, 270, 330};

/// Wheel drive directions d_i in the robot frame as Q14 fixed point (16384 = 1), the
/// columns of the paper's eq. (1): d1 = (-1/2, sqrt3/2), d2 = (-1/2, -sqrt3/2), d3 = (1, 0).
/// sqrt3/2 = 14189 / 16384 within 2e-5. Integers, so the Mega and the host compute the same
/// drives bit for bit (inverse_kinematics.h).
constexpr int16_t kWheelDirXQ14[kNumWheels] = {-8192, -8192, 16384};
constexpr int16_t kWheelDirYQ14[kNumWheels] = {14189, -14189, 0};
/// One in the Q14 fixed point of kWheelDirXQ14 and kWheelDirYQ14.
constexpr int32_t kQ14One = 16384;

/// Table I motion primitives. Each drives two wheels in opposite senses and leaves one off.
enum class Primitive : uint8_t { kPlusN, kMinusN, kMinusM, kPlusM, kPlusL, kMinusL, kCount };
constexpr uint8_t kNumPrimitives = static_cast<uint8_t>(Primitive::kCount);

/// One row of Table I: wheel states in {-1, 0, +1} (+1 drives along the wheel's direction
/// d_i) and the resulting heading of travel in the robot frame, degrees.
struct PrimitiveRow {
  const char* name;          ///< Paper's label, e.g. "+N".
  int8_t wheel[kNumWheels];  ///< Table I wheel states.
  int16_t heading_deg;       ///< Direction of travel, robot frame (DESIGN.md section 3).
};

/// Table I, in the order of Primitive. Headings follow from the wheel model
/// v = (2/3) sum d_i v_i with d1 = (-1/2, sqrt3/2), d2 = (-1/2, -sqrt3/2), d3 = (1, 0).
constexpr PrimitiveRow kPrimitives[kNumPrimitives] = {
    {"+N", {0, 1, -1}, 210}, {"-N", {0, -1, 1}, 30},  {"-M", {1, -1, 0}, 90},
    {"+M", {-1, 1, 0}, 270}, {"+L", {1, 0, -1}, 150}, {"-L", {-1, 0, 1}, 330},
};

/// The primitive that drives straight away from sensor k: heading = bearing_k + 180 deg.
constexpr Primitive kAwayFromSensor[kNumSensors] = {
    Primitive::kPlusN,  Primitive::kPlusM,  Primitive::kMinusL,
    Primitive::kMinusN, Primitive::kMinusM, Primitive::kPlusL,
};

/// Servo angle, degrees, that holds the arm upright (both servos).
constexpr uint8_t kServoUprightDeg = 90;

/// A pair of servo angles, degrees in [0, 180]. Servo 1 at 45 tilts the arm left (+y),
/// servo 2 at 45 tilts it forward (+x); 90/90 is upright.
struct ArmPose {
  uint8_t servo1_deg;
  uint8_t servo2_deg;
};

/// Same angles on both servos. (Written out: C++14 has no defaulted comparisons.)
inline bool operator==(ArmPose a, ArmPose b) {
  return a.servo1_deg == b.servo1_deg && a.servo2_deg == b.servo2_deg;
}
/// Not operator==.
inline bool operator!=(ArmPose a, ArmPose b) {
  return !(a == b);
}

/// The upright (default) arm pose.
constexpr ArmPose kArmUpright = {kServoUprightDeg, kServoUprightDeg};

/// How a stimulated sensor maps to an arm pose.
enum class ArmMapping : uint8_t {
  kGeometric,  ///< Default: tilt 45 deg straight away from the sensor, both servos combined.
  kPaper,      ///< Table II verbatim (not self-consistent; see docs/platform.md).
};

/// Table II of the paper, verbatim: servo 1 and servo 2 angles per stimulated sensor.
constexpr ArmPose kArmTableII[kNumSensors] = {
    {90, 45}, {90, 135}, {45, 90}, {135, 90}, {90, 135}, {90, 45},
};

/// Geometric mapping: the arm tilted by 45 deg from vertical, with the tip pointing at
/// bearing_k + 180 deg. With servo angles a = 90 - servo1 (left) and b = 90 - servo2 (forward)
/// the tip is L (sin b, cos b sin a, cos b cos a), so sin b = sin45 cos(phi) and
/// sin a = sin45 sin(phi) / cos b. Rounded to whole degrees; tests recompute it.
constexpr ArmPose kArmGeometric[kNumSensors] = {
    {117, 128}, {135, 90}, {117, 52}, {63, 52}, {45, 90}, {63, 128},
};

/// The arm pose that answers a stimulus on sensor k under a mapping.
inline ArmPose arm_pose_away_from(uint8_t sensor, ArmMapping mapping) {
  return mapping == ArmMapping::kPaper ? kArmTableII[sensor] : kArmGeometric[sensor];
}

/// Wheel commands of a primitive scaled to full drive.
inline void primitive_drive(Primitive p, int8_t drive[kNumWheels]) {
  for (uint8_t i = 0; i < kNumWheels; ++i) {
    drive[i] = static_cast<int8_t>(kPrimitives[static_cast<uint8_t>(p)].wheel[i] * kFullDrive);
  }
}

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_PLATFORM_H_
