// The social force model in the form of Moussaid, Helbing et al. (2009), with the constants
// and obstacle and goal terms of lightsfm (Perez-Higueras et al.), the model HuNavSim runs.
// Equations and sources: docs/people.md.
#include <algorithm>
#include <cmath>

#include "people_internal.h"

namespace hribench::sim {
namespace {

// constants: lightsfm's defaults (docs/people.md)
constexpr double kLambda = 2.0;           // weight of the relative velocity in D
constexpr double kGamma = 0.35;           // B = gamma |D|, m
constexpr double kN = 2.0;                // angular width of the sideways term
constexpr double kNPrime = 3.0;           // angular width of the slowing term
constexpr double kSocialFactor = 2.1;     // A, m/s^2 (lightsfm forceFactorSocial)
constexpr double kObstacleFactor = 10.0;  // A_o, m/s^2
constexpr double kObstacleSigma_m = 0.2;  // sigma_o, m
constexpr double kGoalFactor = 2.0;       // alpha
constexpr double kRelaxation_s = 0.5;     // tau, s

// Force on i from agent j (positions and velocities), per unit mass, m/s^2.
Vec2 social_force(const Vec2& pi, const Vec2& vi, const Vec2& pj, const Vec2& vj) {
  const Vec2 d = pj - pi;
  const double dist = d.norm();
  if (dist < 1e-9) return {0.0, 0.0};
  const Vec2 e = d / dist;
  const Vec2 big_d = kLambda * (vi - vj) + e;
  const double len = big_d.norm();
  if (len < 1e-9) return {0.0, 0.0};
  const Vec2 t = big_d / len;
  // theta: the signed angle from t to e
  const double theta = std::atan2(t.x() * e.y() - t.y() * e.x(), t.dot(e));
  const double b = kGamma * len;
  const Vec2 t_left(-t.y(), t.x());
  const double slow = std::exp(-dist / b - (kNPrime * b * theta) * (kNPrime * b * theta));
  const double turn = std::exp(-dist / b - (kN * b * theta) * (kN * b * theta));
  // sign(theta) is discontinuous at theta = 0, where the published form (Moussaid et al.
  // 2009; pedsim, lightsfm) leaves it: a pair held pressed into each other at zero relative
  // velocity has D = e, and theta is then +-1e-17 rad from rounding alone, so its sidestep
  // would flip with rounding-level differences of the state. Below 1e-9 rad it counts as 0
  constexpr double kThetaZeroRad = 1e-9;
  const double sign = theta > kThetaZeroRad ? 1.0 : (theta < -kThetaZeroRad ? -1.0 : 0.0);
  return -kSocialFactor * (slow * t + sign * turn * t_left);
}

// Repulsion of a surface at distance `gap_m` from the person's centre, along `away`.
Vec2 obstacle_force(double gap_m, double radius_m, const Vec2& away) {
  return kObstacleFactor * std::exp(-(gap_m - radius_m) / kObstacleSigma_m) * away;
}

// The nearest point of a box to p.
Vec2 nearest_on_box(const Box& b, const Vec2& p) {
  return {std::clamp(p.x(), b.min.x(), b.max.x()), std::clamp(p.y(), b.min.y(), b.max.y())};
}

class SocialForce final : public HumanModel {
 public:
  Vec2 next_velocity(const HumanSpec& spec, PersonState& st, const Surroundings& around,
                     double dt_s) const override {
    const Body& me = around.people[around.self];
    const Vec2 pos = me.position_m, v = st.velocity_mps;
    const detail::Effect fx = detail::behave(spec, st, pos, around);
    const detail::Aim aim = fx.override_aim ? fx.aim : detail::path_aim(spec, st, pos, around.t_us);
    const double v_max = std::max(aim.speed_mps, st.desired_speed_mps);

    // goal: relax toward the preferred velocity (a scared person's never toward the robot)
    Vec2 preferred = detail::preferred_velocity(aim, pos);
    if (fx.shun_robot) {
      const Vec2 to_robot = around.robot.position_m - pos;
      if (to_robot.norm() > 1e-9) {
        const Vec2 u = to_robot / to_robot.norm();
        preferred -= std::max(0.0, preferred.dot(u)) * u;
      }
    }
    Vec2 force = kGoalFactor * (preferred - v) / kRelaxation_s;
    // other people (taken from the decision's table when it has one: the same numbers)
    const size_t n = around.people.size();
    const bool table = around.social_forces.size() == n * n;
    for (size_t j = 0; j < n; ++j) {
      if (j == around.self) continue;
      force +=
          table ? around.social_forces[around.self * n + j]
                : social_force(pos, v, around.people[j].position_m, around.people[j].velocity_mps);
    }
    // the robot, as this person perceives it
    if (fx.robot_factor > 0.0) {
      if (fx.robot_as == RobotAs::kAgent) {
        force += fx.robot_factor *
                 social_force(pos, v, around.robot.position_m, around.robot.velocity_mps);
      } else if (fx.robot_as == RobotAs::kObstacle) {
        const Vec2 d = pos - around.robot.position_m;
        const double c = d.norm();
        if (c > 1e-9) {
          force +=
              fx.robot_factor * obstacle_force(c - around.robot.radius_m, spec.radius_m, d / c);
        }
      }
    }
    // walls and boxes, each from its nearest point
    for (const Box& box : around.obstacles) {
      const Vec2 d = pos - nearest_on_box(box, pos);
      const double gap = d.norm();
      if (gap > 1e-9) force += obstacle_force(gap, spec.radius_m, d / gap);
    }

    // semi-implicit Euler: the new velocity, clamped to the top speed, moves the body
    Vec2 next = v + force * dt_s;
    const double speed = next.norm();
    if (speed > v_max) next *= v_max / speed;
    return next;
  }
};

}  // namespace

const HumanModel& social_force_model() {
  static const SocialForce model;
  return model;
}

/// One evaluation of the interaction force, for the hand-worked test.
Vec2 social_force_between(const Vec2& pi, const Vec2& vi, const Vec2& pj, const Vec2& vj) {
  return social_force(pi, vi, pj, vj);
}

}  // namespace hribench::sim
