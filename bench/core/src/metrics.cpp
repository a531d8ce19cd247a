#include "hribench/core/metrics.h"

#include <algorithm>
#include <cstring>

namespace hribench::core {
namespace {

double seconds(int64_t t_us) {
  return static_cast<double>(t_us) * 1e-6;
}

}  // namespace

Metrics::Metrics(const sim::WorldModel& model, double safe_distance_m)
    : model_(model), safe_m_(safe_distance_m) {
  const sim::WorldState start = sim::make_state(model, 0);
  clearance_m_ = sim::clearance_m(model, start);
  arm_clearance_m_ = sim::arm_clearance_m(model, start);
  s_.min_clearance_m = clearance_m_;
  s_.min_arm_clearance_m = arm_clearance_m_;
  observe(start, 0);
}

void Metrics::on_step(const sim::WorldState& state, int64_t dt_us) {
  clearance_m_ = sim::clearance_m(model_, state);
  arm_clearance_m_ = sim::arm_clearance_m(model_, state);
  observe(state, dt_us);
}

void Metrics::observe(const sim::WorldState& state, int64_t dt_us) {
  const double dt_s = seconds(dt_us);
  s_.min_clearance_m = std::min(s_.min_clearance_m, clearance_m_);
  s_.min_arm_clearance_m = std::min(s_.min_arm_clearance_m, arm_clearance_m_);

  // a step is charged to the state it ends in
  const bool contact = clearance_m_ <= 0.0;
  if (contact) {
    s_.contact_time_s += dt_s;
    if (!in_contact_) {
      ++s_.contacts;
      if (!s_.first_contact_s) s_.first_contact_s = seconds(state.t_us);
    }
  }
  in_contact_ = contact;

  const bool unsafe = clearance_m_ < safe_m_;
  if (unsafe) {
    s_.time_unsafe_s += dt_s;
    const bool at_rest =
        drive_[0] == 0 && drive_[1] == 0 && drive_[2] == 0 && arm_ == controller::kArmUpright;
    if (at_rest) s_.time_unsafe_at_rest_s += dt_s;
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
  const double latency_s = seconds(t_us - unsafe_since_us_);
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
  if (moving) ++s_.base_moves;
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
}

Summary Metrics::finish(const sim::WorldState& state) {
  Summary out = s_;
  // an intrusion still open and unanswered when the run ends was never answered
  if (in_unsafe_ && !answered_) ++out.unanswered_intrusions;
  out.duration_s = seconds(state.t_us);
  out.base_travel_m = state.travel_m;
  if (answered_count_ > 0) out.reaction_latency_s = latency_sum_s_ / answered_count_;
  out.mean_loop_s = out.loops > 0 ? seconds(loop_sum_us_) / out.loops : 0.0;
  return out;
}

}  // namespace hribench::core
