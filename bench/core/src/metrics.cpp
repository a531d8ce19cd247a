#include "hribench/core/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace hribench::core {
namespace {

double seconds(int64_t t_us) {
  return static_cast<double>(t_us) * 1e-6;
}

// A time the summary reports: the microsecond count divided, not multiplied, by 10^6, so
// the result is the double nearest the exact value and 12,021,000 us prints as 12.021, not
// 12.020999999999999 (1e-6 is not exact in binary). In-run arithmetic keeps seconds().
double reported_s(int64_t t_us) {
  return static_cast<double>(t_us) / 1e6;
}

// Thresholds of the social-navigation metrics (docs/metrics.md gives their sources).
constexpr double kIntimateM = 0.45;  // Hall's proxemic zones, as HuNavSim uses them
constexpr double kPersonalM = 1.2;
constexpr double kSocialM = 3.6;
constexpr double kDangerM = 0.2;            // CrowdNav's discomfort distance
constexpr double kContactTowardMps = 0.05;  // who moved into a contact
// closing speeds below this are rounding of positions, not an approach (1 um/s)
constexpr double kClosingMps = 1e-6;

}  // namespace

Metrics::Metrics(const sim::WorldModel& model, double safe_distance_m, const SsmSpec& ssm)
    : model_(model), safe_m_(safe_distance_m), ssm_(ssm, model.platform, model.sonar) {
  const sim::WorldState start = sim::make_state(model, 0);
  from_base_.resize(start.humans.size());
  clearance_m_ = sim::clearance_m(model, start, from_base_);
  s_.min_clearance_m = clearance_m_;
  s_.min_arm_clearance_m = sim::arm_clearance_m(model, start);
  last_robot_m_ = start.position;
  last_heading_rad_ = start.heading_rad;
  last_people_m_ = start.humans;
  walked_m_.assign(start.humans.size(), 0.0);
  s_.min_ssm_margin_m = std::numeric_limits<double>::infinity();
  observe(start, 0);
}

double Metrics::reaction_time_s(int64_t t_us) const {
  return seconds(reaction_time_us(t_us));
}

const SsmModel::Head& Metrics::ssm_head(int64_t t_us) const {
  const int64_t t_r_us = reaction_time_us(t_us);
  if (t_r_us != ssm_head_t_r_us_) {
    ssm_head_ = ssm_.head(seconds(t_r_us));
    ssm_head_t_r_us_ = t_r_us;
  }
  return ssm_head_;
}

void Metrics::observe_motion(const sim::WorldState& state, int64_t dt_us,
                             const ReferenceSteps* steps) {
  const double dt_s = seconds(dt_us);
  // velocities from successive positions: nothing here depends on how the world moves
  // people or the robot; at the start (dt 0) everything stands
  const double inv_dt = dt_s > 0.0 ? 1.0 / dt_s : 0.0;
  // a robot at rest (most steps) skips the root and the remainder: both would give +0
  // exactly, so the sums below are unchanged to the bit
  const bool moved = state.position != last_robot_m_;
  const sim::Vec2 robot_v = step_velocity_mps(last_robot_m_, state.position, dt_us);
  if (moved) s_.path_length_m += (state.position - last_robot_m_).norm();
  // over a long step in the reference's robot steps, as those steps count it
  if (steps != nullptr) {
    not_moving_us_ += steps->still_us;
  } else if (robot_still(last_robot_m_, last_heading_rad_, state.position, state.heading_rad,
                         dt_us)) {
    not_moving_us_ += dt_us;
  }
  // the samples at the step's end take the robot's velocity over the reference's last step
  // there: over a long step whose robot velocity varied, the last of `steps`, in the same
  // arithmetic as that step's own (so the same bits)
  const bool sample_moved = steps != nullptr ? state.position != steps->last_from_m : moved;
  const sim::Vec2 sample_v =
      steps != nullptr ? step_velocity_mps(steps->last_from_m, state.position, steps->last_dt_us)
                       : robot_v;

  const SsmModel::Head& head = ssm_head(state.t_us);
  double margin_m = std::numeric_limits<double>::infinity();
  // a margin e - S_p(v_r, e) rises with the clearance e at a slope of at least 1 - k (S_p
  // is non-decreasing in the range, at a slope of k = tan(cone / 2) at most, across the
  // near-speed switch and the floor too), and a speed toward a person, at most the robot's
  // |v|, adds at most |v| (T_r + T_s) to S_p. So a person whose clearance exceeds the least
  // by more than that rise over 1 - k has a larger margin than the nearest person's, and the
  // least margin does not need it. The 1 nm covers the margins' rounding
  double margin_beyond_m = std::numeric_limits<double>::infinity();
  if (const double rise = 1.0 - ssm_.range_slope(); rise > 0.0) {
    // clearance_m_ is the least of from_base_'s edges (sim::clearance_m set both)
    const double speed_mps = sample_moved ? sample_v.norm() : 0.0;
    margin_beyond_m = clearance_m_ + (speed_mps * head.t_h_s + 1e-9) / rise;
  }
  robot_began_ = person_began_ = false;
  for (size_t h = 0; h < model_.humans.size(); ++h) {
    const sim::Vec2 person_v = (state.humans[h] - last_people_m_[h]) * inv_dt;
    // a person standing (most steps of most people) adds +0 to a sum at least +0: none
    if (state.humans[h] != last_people_m_[h]) {
      walked_m_[h] += (state.humans[h] - last_people_m_[h]).norm();
    }
    const auto [edge_m, u] = from_base_[h];
    // speeds along the line between the centres (none when the centres coincide)
    const double robot_toward_mps = sample_v.dot(u);
    const double person_toward_mps = -person_v.dot(u);
    const double closing_mps = robot_toward_mps + person_toward_mps;
    if (closing_mps > kClosingMps) {
      const double ttc_s = std::max(0.0, edge_m) / closing_mps;
      s_.min_time_to_collision_s = std::min(s_.min_time_to_collision_s.value_or(ttc_s), ttc_s);
    }
    if (edge_m <= 0.0) {
      robot_began_ = robot_began_ || robot_toward_mps >= kContactTowardMps;
      person_began_ = person_began_ || person_toward_mps >= kContactTowardMps;
    }
    // the sonar on the rim sees the person's surface at about the clearance
    if (edge_m <= margin_beyond_m) {
      margin_m = std::min(margin_m, margin_at(head, edge_m, robot_toward_mps));
    }
  }
  ssm_margin_m_ = margin_m;
  s_.min_ssm_margin_m = std::min(s_.min_ssm_margin_m, margin_m);
  if (margin_m < 0.0) ssm_violation_us_ += dt_us;

  // proxemic zones and danger of the nearest person, edge to edge
  if (clearance_m_ < kIntimateM) {
    intimate_us_ += dt_us;
  } else if (clearance_m_ < kPersonalM) {
    personal_us_ += dt_us;
  } else if (clearance_m_ < kSocialM) {
    social_us_ += dt_us;
  }
  if (clearance_m_ < kDangerM) danger_us_ += dt_us;

  last_robot_m_ = state.position;
  last_heading_rad_ = state.heading_rad;
  std::copy(state.humans.begin(), state.humans.end(), last_people_m_.begin());
}

double Metrics::threshold_gap_m(double edge_m, int64_t t_us, double robot_max_mps,
                                double enough_m) const {
  if (longest_loop_us_ < 0) return 0.0;
  double gap_m = std::abs(edge_m);  // contact
  for (const double limit_m : {kDangerM, kIntimateM, kPersonalM, kSocialM, safe_m_}) {
    gap_m = std::min(gap_m, std::abs(edge_m - limit_m));
  }
  // margin = edge - S_p(edge), S_p rising with edge at a slope below 1: the margin moves by at most
  // what the edge moves, so |margin| bounds the edge's way to its sign change. S_p rises with the
  // robot's speed toward the person, so over speeds in [0, robot_max_mps] the margin lies between
  // its values at the two ends: both must have one sign. The one at rest is the larger: when
  // it is enough_m or more below 0 already (most steps of a run whose loop passes are long),
  // so is the other, and its way to 0 is not needed
  const SsmModel::Head& head = ssm_head(t_us);
  const double margin_m = margin_at(head, edge_m, 0.0);
  if (robot_max_mps <= 0.0) return std::min(gap_m, std::abs(margin_m));
  if (margin_m <= -enough_m) return std::min(gap_m, enough_m);
  const double fast_m = margin_at(head, edge_m, robot_max_mps);
  if ((margin_m < 0.0) != (fast_m < 0.0)) return 0.0;
  return std::min({gap_m, std::abs(margin_m), std::abs(fast_m)});
}

double Metrics::separation_margin_m(double edge_m, double robot_toward_mps, int64_t t_us) const {
  return margin_at(ssm_head(t_us), edge_m, robot_toward_mps);
}

double Metrics::separation_margin_m(const sim::WorldState& state, sim::Vec2 robot_v) const {
  double margin_m = std::numeric_limits<double>::infinity();
  for (size_t h = 0; h < model_.humans.size(); ++h) {
    const auto [edge_m, u] = sim::person_from_base(model_, state, h);
    margin_m = std::min(margin_m, separation_margin_m(edge_m, robot_v.dot(u), state.t_us));
  }
  return margin_m;
}

void Metrics::observe_between(double clearance_m, double arm_clearance_m, double margin_m,
                              double ttc_s) {
  s_.min_clearance_m = std::min(s_.min_clearance_m, clearance_m);
  s_.min_arm_clearance_m = std::min(s_.min_arm_clearance_m, arm_clearance_m);
  s_.min_ssm_margin_m = std::min(s_.min_ssm_margin_m, margin_m);
  if (std::isfinite(ttc_s)) {
    s_.min_time_to_collision_s = std::min(s_.min_time_to_collision_s.value_or(ttc_s), ttc_s);
  }
}

void Metrics::on_step(const sim::WorldState& state, int64_t dt_us, const ReferenceSteps* steps) {
  clearance_m_ = sim::clearance_m(model_, state, from_base_);
  if (arm_may_lower_min(state)) {
    s_.min_arm_clearance_m = std::min(s_.min_arm_clearance_m, sim::arm_clearance_m(model_, state));
  }
  observe(state, dt_us, steps);
}

bool Metrics::arm_may_lower_min(const sim::WorldState& state) const {
  // the arm's tip lies its reach from the base's centre (0 upright, at most the arm's
  // length), so a person's arm clearance is at least its centre distance less that reach and
  // its radius: its rim clearance plus the base's radius less the reach. While that bound is
  // at least the run's least arm clearance for everyone, the tip is not looked at: the step
  // could not lower it. The 1 nm covers the rounding of both distances and of the turn into
  // the world frame. The least rim clearance (clearance_m_, the least of from_base_'s) is
  // the one to ask: a sum rounds monotonically, so some person's bound is below the least
  // arm clearance exactly when the nearest person's is
  const double above_rim_m = model_.platform.base_radius_m - sim::arm_reach_m(model_, state) - 1e-9;
  return clearance_m_ + above_rim_m < s_.min_arm_clearance_m;
}

void Metrics::observe(const sim::WorldState& state, int64_t dt_us, const ReferenceSteps* steps) {
  s_.min_clearance_m = std::min(s_.min_clearance_m, clearance_m_);

  // a step is charged to the state it ends in
  observe_motion(state, dt_us, steps);
  const bool contact = clearance_m_ <= 0.0;
  if (contact) {
    contact_us_ += dt_us;
    if (!in_contact_) {
      ++s_.contacts;
      if (!s_.first_contact_s) s_.first_contact_s = reported_s(state.t_us);
      // who moved into whom, over the step that began the contact
      if (robot_began_) ++s_.robot_on_person_contacts;
      if (person_began_) ++s_.person_on_robot_contacts;
    }
  }
  in_contact_ = contact;

  const bool unsafe = clearance_m_ < safe_m_;
  if (unsafe) {
    unsafe_us_ += dt_us;
    const bool at_rest =
        drive_[0] == 0 && drive_[1] == 0 && drive_[2] == 0 && arm_ == controller::kArmUpright;
    if (at_rest) unsafe_at_rest_us_ += dt_us;
    if (!in_unsafe_) {
      ++s_.intrusions;
      unsafe_since_us_ = state.t_us;
      answered_ = false;
    }
  } else if (in_unsafe_ && !answered_) {
    ++s_.unanswered_intrusions;
  }
  in_unsafe_ = unsafe;

  if (state.blocked && !blocked_) ++s_.obstacle_contacts;
  blocked_ = state.blocked;
}

void Metrics::response(int64_t t_us) {
  // a command issued before the intrusion began (reported late, as firmware telemetry is)
  // does not answer it
  if (!in_unsafe_ || answered_ || t_us < unsafe_since_us_) return;
  answered_ = true;
  const double latency_s = reported_s(t_us - unsafe_since_us_);
  latency_sum_s_ += latency_s;
  ++answered_count_;
  s_.max_reaction_latency_s = std::max(s_.max_reaction_latency_s.value_or(0.0), latency_s);
}

void Metrics::on_ping(const sim::Ping& ping, int sensor, int64_t t_us) {
  ++s_.pings;
  const bool person_inside = ping.human_range_m && *ping.human_range_m < safe_m_;
  const bool reported_inside = ping.range_m && *ping.range_m < safe_m_;
  if (person_inside && !reported_inside) {
    ++s_.missed_pings;
    missed_.push_back({t_us, sensor, *ping.human_range_m, ping.range_m});
  }
}

void Metrics::on_wheels(const int8_t drive[controller::kNumWheels], int64_t t_us) {
  const bool moving = drive[0] != 0 || drive[1] != 0 || drive[2] != 0;
  if (moving) response(t_us);
  if (std::memcmp(drive, drive_, sizeof drive_) == 0) return;
  std::memcpy(drive_, drive, sizeof drive_);
  if (base_move_.on_command(drive)) ++s_.base_moves;
  ActuatorEvent e;
  e.t_us = t_us;
  e.kind = ActuatorEvent::Kind::kBase;
  std::memcpy(e.drive, drive, sizeof e.drive);
  events_.push_back(e);
}

void Metrics::on_arm(controller::ArmPose pose, int64_t t_us) {
  const bool upright = pose == controller::kArmUpright;
  if (!upright) response(t_us);
  if (pose == arm_) return;
  arm_ = pose;
  if (!upright) ++s_.arm_reactions;
  ActuatorEvent e;
  e.t_us = t_us;
  e.kind = ActuatorEvent::Kind::kArm;
  e.arm = pose;
  events_.push_back(e);
}

void Metrics::on_loop(int64_t duration_us) {
  ++s_.loops;
  loop_sum_us_ += duration_us;
  longest_loop_us_ = std::max(longest_loop_us_, duration_us);
}

Summary Metrics::finish(const sim::WorldState& state) {
  Summary out = s_;
  // an intrusion still open and unanswered when the run ends was never answered
  if (in_unsafe_ && !answered_) ++out.unanswered_intrusions;
  out.duration_s = reported_s(state.t_us);
  out.base_travel_m = state.travel_m;
  if (answered_count_ > 0) out.reaction_latency_s = latency_sum_s_ / answered_count_;
  out.mean_loop_s = out.loops > 0 ? reported_s(loop_sum_us_) / out.loops : 0.0;
  out.contact_time_s = reported_s(contact_us_);
  out.time_unsafe_s = reported_s(unsafe_us_);
  out.time_unsafe_at_rest_s = reported_s(unsafe_at_rest_us_);
  out.time_not_moving_s = reported_s(not_moving_us_);
  out.ssm_violation_time_s = reported_s(ssm_violation_us_);
  const double duration_s = out.duration_s;
  const auto share = [duration_s](double t_s) { return duration_s > 0.0 ? t_s / duration_s : 0.0; };
  out.intimate_space_time_pct = 100.0 * share(reported_s(intimate_us_));
  out.personal_space_time_pct = 100.0 * share(reported_s(personal_us_));
  out.social_space_time_pct = 100.0 * share(reported_s(social_us_));
  out.danger_frequency = share(reported_s(danger_us_));
  for (double walked_m : walked_m_) out.avg_speed_mps.push_back(share(walked_m));
  out.ssm_reaction_time_s = reported_s(reaction_time_us(state.t_us));
  return out;
}

}  // namespace hribench::core
