#include "hribench/sim/kinematics.h"

#include <cmath>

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

Twist paper_eq1_twist(const WheelSpeeds& wheels, double wheel_radius_m) {
  const auto& d = wheel_directions();
  const Eigen::Vector2d v = (1.0 / 3.0) * (d * wheels);
  return {v.x(), v.y(), wheels.sum() / (3.0 * wheel_radius_m)};
}

double wheel_speed_for_top_speed(double top_speed_mps) {
  return top_speed_mps * kSqrt3 / 2.0;
}

}  // namespace hribench::sim
