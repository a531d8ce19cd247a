// Kinematics of the three-wheel omni ("kiwi") base, DESIGN.md section 3.
//
// Wheel i drives along d_i: d1 = (-1/2, sqrt3/2), d2 = (-1/2, -sqrt3/2), d3 = (1, 0), at
// radius R from the centre. Forward model: v_i = d_i . v + R w. Its inverse, used to
// integrate the base, is v = (2/3) sum d_i v_i, w = sum v_i / (3R). The paper prints 1/3
// on the translation rows of its eq. (1); that matrix is not the inverse of the wheel
// model (forward(inverse(v)) = v / 2), so we use 2/3 and keep a test that shows it.
#ifndef HRIBENCH_SIM_KINEMATICS_H_
#define HRIBENCH_SIM_KINEMATICS_H_

#include <array>

#include <Eigen/Core>
#include <Eigen/LU>

#include "hribench/controller/platform.h"

namespace hribench::sim {

/// Base velocity in the robot frame: vx, vy in m/s and w in rad/s.
using Twist = Eigen::Vector3d;
/// Linear speeds of the three wheels along their directions, m/s.
using WheelSpeeds = Eigen::Vector3d;

/// Wheel directions d_i as the columns of a 2x3 matrix.
const Eigen::Matrix<double, 2, 3>& wheel_directions();

/// Wheel speeds that produce `twist`, for wheels at radius `wheel_radius_m`.
WheelSpeeds wheel_speeds(const Twist& twist, double wheel_radius_m);

/// Body twist from wheel speeds (the consistent 2/3 inverse).
Twist body_twist(const WheelSpeeds& wheels, double wheel_radius_m);

/// Body twist when only the wheels with driven[i] set impose their speed and the others
/// turn freely (a motor that is off): of all twists that give the driven wheels their
/// speeds, the one of least norm in (vx, vy, R w), i.e. the base moves no more than the
/// driven wheels make it. With all three driven it is body_twist; with none, zero.
Twist constrained_twist(const WheelSpeeds& wheels, const std::array<bool, 3>& driven,
                        double wheel_radius_m);

/// The paper's eq. (1) as printed, with 1/3 on every row. Kept only to show, in a test,
/// that it is not the inverse of the wheel model.
Twist paper_eq1_twist(const WheelSpeeds& wheels, double wheel_radius_m);

/// Wheel speed, m/s, at full drive on a Table I primitive that moves the base at
/// `top_speed_mps`: each primitive moves the base at (2/sqrt3) v_wheel.
double wheel_speed_for_top_speed(double top_speed_mps);

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_KINEMATICS_H_
