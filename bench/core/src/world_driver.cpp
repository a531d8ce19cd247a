#include "hribench/core/world_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hribench/controller/actuation.h"
#include "hribench/controller/algorithms.h"

namespace hribench::core {
namespace {

int64_t to_us(double s) {
  return std::llround(s * 1e6);
}

// Distance from c to the chord a -> a + d, m.
double chord_distance_m(const sim::Vec2& a, const sim::Vec2& d, const sim::Vec2& c) {
  const sim::Vec2 q = a - c;
  const double dd = d.squaredNorm();
  const double f = dd > 0.0 ? std::clamp(-q.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (q + f * d).norm();
}

}  // namespace

WorldDriver::WorldDriver(const Scenario& scenario, const sim::WorldModel& model, bool trace)
    : model_(model),
      state_(sim::make_state(model, scenario.seed)),
      metrics_(model, scenario.metrics.safe_distance_m, scenario.ssm),
      faults_(scenario.faults),
      trace_(trace),
      end_us_(to_us(scenario.duration_s)),
      step_us_(std::max<int64_t>(1, to_us(model.max_step_s))),
      log_us_(std::max<int64_t>(1, to_us(scenario.log_period_s))),
      next_log_us_(0),
      adaptive_(scenario.step_mode == StepMode::kAdaptive && scenario.faults.empty()),
      quiet_from_(model.humans.size()) {
  log_row();
}

void WorldDriver::log_row() {
  while (next_log_us_ <= state_.t_us) {
    if (trace_ && next_log_us_ == state_.t_us) {
      rows_.push_back(make_trace_row(model_, state_, readings_, metrics_.clearance_m(),
                                     metrics_.arm_clearance_m()));
      // with nobody in the world (or a recorded run without a track) the margin is
      // unbounded: an empty field, not "inf", which no reader takes as a number
      if (const double m = metrics_.ssm_margin_m(); std::isfinite(m)) {
        rows_.back().ssm_margin_m = m;
      }
      if (!faults_.empty()) rows_.back().faults = faults_.active_names(state_.t_us);
    }
    next_log_us_ += log_us_;
  }
}

void WorldDriver::advance_to(int64_t t_us) {
  t_us = std::min(t_us, end_us_);
  if (t_us <= clock_us_) return;
  // a deferred advance: the world is quiet to t_us, so the one step sync() takes later
  // from the world's own time ends in the state the reference's steps reach (the
  // robot's pose and arm do not move, the people are where their paths say) and charges
  // the metrics what they would (no threshold is crossed on the way). A traced run keeps
  // its steps, as its rows fall between
  if (adaptive_ && !trace_ && t_us <= quiet_until_us()) {
    clock_us_ = t_us;
    return;
  }
  sync();
  step_to(t_us);
  clock_us_ = state_.t_us;
}

int64_t WorldDriver::quiet_until_us() {
  if (quiet_until_us_ < 0) quiet_until_us_ = quiet_end_us(end_us_);
  return quiet_until_us_;
}

void WorldDriver::step_to(int64_t t_us) {
  while (state_.t_us < t_us) {
    const int64_t grid = (state_.t_us / step_us_ + 1) * step_us_;
    int64_t next = std::min({t_us, grid, next_log_us_});
    bool quiet = false;
    if (adaptive_ && next < t_us) {
      // a traced run keeps its rows' instants; an untraced one has no use for them
      const int64_t stop_us = trace_ ? std::min(t_us, next_log_us_) : t_us;
      if (stop_us > next) {
        const int64_t quiet_us = quiet_end_us(stop_us);
        if (quiet_us > next) {
          next = quiet_us;
          quiet = true;
          std::copy(state_.humans.begin(), state_.humans.end(), quiet_from_.begin());
        }
      }
    }
    const int64_t dt = next - state_.t_us;
    // a hook for models that act between the board's calls (faults; an mcu reset or stall
    // model would go here too, and must make quiet_end_us return 0 while it acts)
    if (!faults_.empty()) {
      if (faults_.has_actuator_faults()) faults_.apply_actuators(state_);
      faults_.on_step(state_.t_us, dt);
    }
    sim::step(model_, state_, dt);
    metrics_.on_step(state_, dt);
    if (quiet) observe_quiet_step();
    if (state_.t_us >= next_log_us_) log_row();
  }
}

int64_t WorldDriver::quiet_end_us(int64_t stop_us) {
  const sim::WorldState& s = state_;
  for (int i = 0; i < controller::kNumWheels; ++i) {
    if (s.drive[i] != 0 || s.wheel_mps[i] != 0.0) return 0;
  }
  if (s.servo1_deg != s.servo1_cmd_deg || s.servo2_deg != s.servo2_cmd_deg) return 0;

  return people_quiet_end_us(stop_us);
}

int64_t WorldDriver::people_quiet_end_us(int64_t stop_us) {
  const sim::WorldState& s = state_;
  const size_t n = model_.humans.size();
  // each person on one straight piece (of its path, or between two decisions): its chord
  // over the step is its path, and its speed is the piece's (zero while it waits)
  int64_t end_us = stop_us;
  piece_speed_mps_.resize(n);
  for (size_t h = 0; h < n; ++h) {
    const PersonPiece piece = person_piece(h);
    if (piece.end_us <= s.t_us) return 0;
    end_us = std::min(end_us, piece.end_us);
    piece_speed_mps_[h] = piece.velocity_mps.norm();
  }
  // each clearance may use at most half its way to the nearest threshold. Whether the
  // world is quiet at all does not depend on the budget, and a clearance whose half-way
  // time reaches past horizon_s cannot end the step before the pieces do (the step ends at
  // the whole microsecond below the budget): such a clearance is passed over, in squares,
  // without its root and division. The margins keep the skip clear of rounding
  double budget_s = static_cast<double>(stop_us - s.t_us) * 1e-6;
  const double horizon_s = static_cast<double>(end_us - s.t_us) * 1e-6 * (1.0 + 1e-9) + 2e-6;
  const auto within = [&budget_s](double gap_m, double closing_mps) {
    if (closing_mps <= 0.0) return true;
    if (gap_m <= 0.0) return false;
    budget_s = std::min(budget_s, 0.5 * gap_m / closing_mps);
    return true;
  };
  for (size_t h = 0; h < n; ++h) {
    const double speed_mps = piece_speed_mps_[h];
    const double r_m = model_.humans[h].radius_m();
    const double edge_m = (s.humans[h] - s.position).norm() - model_.platform.base_radius_m - r_m;
    // a gap of 0 refuses even a person who stands: until the first loop pass ends, the
    // reaction time T_r is the time since the start, so the separation margin moves with
    // the clock itself, at no closing speed (a long step across its sign change would
    // charge the whole step to the sign at its end)
    const double gap_m = metrics_.threshold_gap_m(edge_m, s.t_us);
    if (gap_m <= 0.0 || !within(gap_m, speed_mps)) return 0;
    for (size_t j = h + 1; j < n; ++j) {
      const double closing_mps = speed_mps + piece_speed_mps_[j];
      const double rr_m = r_m + model_.humans[j].radius_m();
      const double far_m = 2.0 * horizon_s * closing_mps + rr_m + 1e-9;
      if ((s.humans[h] - s.humans[j]).squaredNorm() > far_m * far_m) continue;
      const double pair_m = (s.humans[h] - s.humans[j]).norm() - rr_m;
      if (!within(pair_m, closing_mps)) return 0;
    }
    for (const sim::Box& box : model_.obstacles) {
      if (!within(sim::distance_to_box(box, s.humans[h]) - r_m, speed_mps)) return 0;
    }
  }
  end_us = std::min(end_us, s.t_us + static_cast<int64_t>(std::floor(budget_s * 1e6)));
  if (end_us >= stop_us) return stop_us;
  return end_us / step_us_ * step_us_;
}

WorldDriver::PersonPiece WorldDriver::person_piece(size_t h) const {
  const sim::WorldState& s = state_;
  const sim::PersonState& p = s.people[h];
  if (model_.humans[h].spec().model != sim::HumanModelKind::kScripted) {
    // a reactive person walks straight at its command until the next decision; a decision
    // due now is taken by the grid step that starts here (it needs the robot's motion in it)
    return {p.command_mps, s.people_decide_us > s.t_us ? s.people_decide_us : s.t_us};
  }
  size_t hint = s.human_hint[h];
  const sim::HumanTrack::Piece piece =
      model_.humans[h].piece_at(static_cast<double>(p.path_us) * 1e-6, &hint);
  if (!std::isfinite(piece.t1_s)) return {piece.velocity_mps, std::numeric_limits<int64_t>::max()};
  // stop a microsecond short of the corner; the grid step after takes it as the reference
  // does. The path clock runs with the world's while nobody touches
  const int64_t left_us = static_cast<int64_t>(std::floor(piece.t1_s * 1e6)) - 1 - p.path_us;
  return {piece.velocity_mps, s.t_us + std::max<int64_t>(0, left_us)};
}

void WorldDriver::observe_quiet_step() {
  // the robot stood: each person's chord from quiet_from_ is its path over the step
  const sim::Vec2 tip = sim::arm_tip(model_, state_);
  double clearance_m = std::numeric_limits<double>::infinity(), arm_m = clearance_m;
  for (size_t h = 0; h < model_.humans.size(); ++h) {
    const sim::Vec2 a = quiet_from_[h], d = state_.humans[h] - a;
    const double r_m = model_.humans[h].radius_m();
    clearance_m = std::min(
        clearance_m, chord_distance_m(a, d, state_.position) - model_.platform.base_radius_m - r_m);
    arm_m = std::min(arm_m, chord_distance_m(a, d, tip) - r_m);
  }
  metrics_.observe_between(clearance_m, arm_m, state_.t_us);
}

sim::Ping WorldDriver::ping(int k) {
  sync();
  sim::Ping p = sim::ping(model_, state_, k);
  faults_.on_ping(model_, state_, k, state_.t_us, p);
  metrics_.on_ping(p, k, state_.t_us);
  return p;
}

void WorldDriver::command_wheels(const int8_t drive[controller::kNumWheels]) {
  sync();
  for (int i = 0; i < controller::kNumWheels; ++i) {
    state_.drive[i] = static_cast<int8_t>(controller::clamp_drive(drive[i]));
  }
  metrics_.on_wheels(state_.drive.data(), state_.t_us);
}

void WorldDriver::command_arm(controller::ArmPose pose) {
  sync();
  state_.servo1_cmd_deg = std::min<uint8_t>(pose.servo1_deg, 180);
  state_.servo2_cmd_deg = std::min<uint8_t>(pose.servo2_deg, 180);
  metrics_.on_arm(pose, state_.t_us);
}

RunOutput WorldDriver::finish(const Scenario& scenario) {
  advance_to(end_us_);
  sync();
  RunOutput out;
  out.scenario = scenario.name;
  out.algorithm = controller::algorithm_name(scenario.robot.algorithm);
  out.seed = scenario.seed;
  out.safe_distance_m = scenario.metrics.safe_distance_m;
  const controller::ParamValues values = scenario.params();
  const controller::ParamText* text = controller::algorithm_param_text(scenario.robot.algorithm);
  for (uint8_t i = 0; i < values.count; ++i) out.params.emplace_back(text[i].name, values.value[i]);
  out.summary = metrics_.finish(state_);
  out.trace = std::move(rows_);
  out.num_humans = model_.humans.size();
  out.events = metrics_.events();
  out.missed_pings = metrics_.missed_pings();
  out.faults = faults_.specs();
  out.fault_active_s = faults_.active_s();
  return out;
}

}  // namespace hribench::core
