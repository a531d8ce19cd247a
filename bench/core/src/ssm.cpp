#include "hribench/core/ssm.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hribench::core {

SsmModel::SsmModel(const SsmSpec& spec, const sim::PlatformSpec& platform,
                   const sim::SonarSpec& sonar)
    : spec_(spec),
      // a first-order spin-down from v covers v tau in all: its equivalent stopping time is tau
      stopping_time_s_(platform.spin_down_tau_s + spec.added_stopping_time_s),
      resolution_m_(sonar.resolution_m),
      lateral_per_m_(std::tan(0.5 * sonar.cone_deg * std::numbers::pi / 180.0)) {}

SsmTerms SsmModel::sum(double human_speed_mps, double v_r_mps, double loop_period_s,
                       double range_m) const {
  SsmTerms t;
  t.human_speed_mps = human_speed_mps;
  t.reaction_time_s = loop_period_s + spec_.added_reaction_time_s;
  t.stopping_time_s = stopping_time_s_;
  t.s_h_m = human_speed_mps * (t.reaction_time_s + t.stopping_time_s);
  t.s_r_m = v_r_mps * t.reaction_time_s;
  t.s_s_m = v_r_mps * t.stopping_time_s;
  t.c_m = spec_.intrusion_distance_m;
  t.z_d_m = resolution_m_ + range_m * lateral_per_m_;
  t.z_r_m = spec_.position_uncertainty_m;
  t.total_m = t.s_h_m + t.s_r_m + t.s_s_m + t.c_m + t.z_d_m + t.z_r_m;
  return t;
}

SsmModel::Head SsmModel::head(double loop_period_s) const {
  Head h;
  h.t_r_s = loop_period_s + spec_.added_reaction_time_s;
  h.t_h_s = h.t_r_s + stopping_time_s_;
  h.near_s_h_m = spec_.human_speed_near_mps * h.t_h_s;
  h.walking_s_h_m = spec_.human_speed_mps * h.t_h_s;
  // sum()'s first four terms at v_r = +0, as they are: S_r and S_s are 0 T_r and 0 T_s
  const double s_r = 0.0 * h.t_r_s, s_s = 0.0 * stopping_time_s_;
  h.near_still_m = h.near_s_h_m + s_r + s_s + spec_.intrusion_distance_m;
  h.walking_still_m = h.walking_s_h_m + s_r + s_s + spec_.intrusion_distance_m;
  return h;
}

SsmTerms SsmModel::at(double robot_speed_toward_mps, double loop_period_s, double range_m) const {
  const double v_r = std::max(0.0, robot_speed_toward_mps);
  const double r = std::max(0.0, range_m);
  // ISO 13855: K = 2000 mm/s when that gives at most 500 mm, else 1600 mm/s but never
  // less than 500 mm
  const SsmTerms near = sum(spec_.human_speed_near_mps, v_r, loop_period_s, r);
  if (near.total_m <= spec_.near_distance_m) return near;
  SsmTerms walking = sum(spec_.human_speed_mps, v_r, loop_period_s, r);
  walking.total_m = std::max(walking.total_m, spec_.near_distance_m);
  return walking;
}

double SsmModel::self_consistent_m(double robot_speed_toward_mps, double loop_period_s) const {
  // S_p = A + k r, and with r = S_p: S_p = A / (1 - k), A the terms at range 0
  const double v_r = std::max(0.0, robot_speed_toward_mps);
  const auto fixed_point = [&](double human_speed_mps) {
    return sum(human_speed_mps, v_r, loop_period_s, 0.0).total_m / (1.0 - lateral_per_m_);
  };
  const double near_m = fixed_point(spec_.human_speed_near_mps);
  if (near_m <= spec_.near_distance_m) return near_m;
  return std::max(spec_.near_distance_m, fixed_point(spec_.human_speed_mps));
}

}  // namespace hribench::core
