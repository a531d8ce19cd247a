#include "hribench/sim/kinematics.h"

#include <cmath>

#include <Eigen/Dense>

namespace hribench::sim {
namespace {

const double kSqrt3 = std::sqrt(3.0);

}  // namespace

const Eigen::Matrix<double, 2, 3>& wheel_directions() {
  static const Eigen::Matrix<double, 2, 3> d = [] {
    Eigen::Matrix<double, 2, 3> m;
    m << -0.5, -0.5, 1.0, kSqrt3 / 2.0, -kSqrt3 / 2.0, 0.0;
    return m;
  }();
  return d;
}

WheelSpeeds wheel_speeds(const Twist& twist, double wheel_radius_m) {
  const auto& d = wheel_directions();
  WheelSpeeds v;
  for (int i = 0; i < 3; ++i) {
    v[i] = d(0, i) * twist[0] + d(1, i) * twist[1] + wheel_radius_m * twist[2];
  }
  return v;
}

Twist body_twist(const WheelSpeeds& wheels, double wheel_radius_m) {
  const auto& d = wheel_directions();
  const Eigen::Vector2d v = (2.0 / 3.0) * (d * wheels);
  return {v.x(), v.y(), wheels.sum() / (3.0 * wheel_radius_m)};
}

Twist constrained_twist(const WheelSpeeds& wheels, const std::array<bool, 3>& driven,
                        double wheel_radius_m) {
  const auto& d = wheel_directions();
  // rows of the forward model in z = (vx, vy, R w): v_i = [d_ix, d_iy, 1] . z
  Eigen::Matrix<double, 3, 3> a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    if (!driven[i]) continue;
    a.row(n) << d(0, i), d(1, i), 1.0;
    v[n] = wheels[i];
    ++n;
  }
  if (n == 0) return Twist::Zero();
  // least-norm solution z = A^T (A A^T)^-1 v over the n driven rows
  const Eigen::MatrixXd an = a.topRows(n);
  const Eigen::VectorXd z = an.transpose() * (an * an.transpose()).inverse() * v.head(n);
  return {z[0], z[1], z[2] / wheel_radius_m};
}

Twist paper_eq1_twist(const WheelSpeeds& wheels, double wheel_radius_m) {
  const auto& d = wheel_directions();
  const Eigen::Vector2d v = (1.0 / 3.0) * (d * wheels);
  return {v.x(), v.y(), wheels.sum() / (3.0 * wheel_radius_m)};
}

double wheel_speed_for_top_speed(double top_speed_mps) {
  return top_speed_mps * kSqrt3 / 2.0;
}

}  // namespace hribench::sim
