#include "hribench/core/world_driver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hribench/controller/actuation.h"
#include "hribench/controller/algorithms.h"
#include "hribench/sim/motor_model.h"
#include "hribench/sim/people.h"
#include "hribench/sim/robot_step.h"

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

// Where on the chord a -> a + d the point nearest c lies, as a fraction in [0, 1].
double chord_fraction(const sim::Vec2& a, const sim::Vec2& d, const sim::Vec2& c) {
  const double dd = d.squaredNorm();
  return dd > 0.0 ? std::clamp(-(a - c).dot(d) / dd, 0.0, 1.0) : 0.0;
}

// The least time to collision strictly inside a step over which a person's position
// relative to the robot moves from q at constant velocity v (m, m/s) for dt_s, with
// contact at a centre distance of reach_m; +inf when it has no interior minimum. As the
// metrics define it (metrics.cpp), ttc = (D - reach) / c with D the centre distance and c
// = -dD/dt its closing speed. With b the miss distance and u the way left to the point of
// closest approach, D^2 = b^2 + u^2 and ttc w = (D^2 - reach D) / u for a speed w; its one
// stationary point for b > reach is where D^3 - 2 b^2 D + reach b^2 = 0, D > b (Newton from
// D = sqrt(2) b, which lies right of the root: the cubic is convex there).
// The time to collision at `tau_s` before closest approach, for a relative speed squared
// ww and a centre distance d_m there; +inf when not closing in (the metrics' kClosingMps).
double ttc_at_s(double ww, double tau_s, double d_m, double reach_m) {
  const double closing_mps = d_m > 0.0 ? ww * tau_s / d_m : 0.0;
  if (closing_mps <= 1e-6) return std::numeric_limits<double>::infinity();
  return std::max(0.0, d_m - reach_m) / closing_mps;
}

// interior_time_to_collision_s's `least_s` is the run's least time to collision so far: a
// piece whose every time to collision is surely above it changes nothing and returns +inf
// unsolved. Each is max(0, D - reach) / c with D >= b and c <= w, so at least
// (b - reach) / w; the factor 1 + 1e-9 keeps the test clear of the rounding of b, w and
// the solve.
double interior_time_to_collision_s(const sim::Vec2& q, const sim::Vec2& v, double dt_s,
                                    double grid_s, double reach_m, double least_s) {
  const double ww = v.squaredNorm();
  if (ww <= 0.0) return std::numeric_limits<double>::infinity();
  const double w = std::sqrt(ww);
  const double tau0_s = -q.dot(v) / ww;  // time from the start to closest approach
  const double b = std::abs(q.x() * v.y() - q.y() * v.x()) / w;
  if (tau0_s <= 0.0) return std::numeric_limits<double>::infinity();
  if (b - reach_m >= least_s * (1.0 + 1e-9) * w) return std::numeric_limits<double>::infinity();
  // the first sample the reference's grid takes on this straight piece, one grid step in:
  // a piece that begins at a corner of a path (or when a wheel reaches its speed) may
  // close in fastest at its start
  double first_s = std::numeric_limits<double>::infinity();
  if (grid_s < dt_s) {
    const sim::Vec2 at = q + grid_s * v;
    first_s = ttc_at_s(ww, tau0_s - grid_s, at.norm(), reach_m);
  }
  if (b <= reach_m) return first_s;
  const double bb = b * b;
  double d = std::sqrt(2.0) * b;
  for (int i = 0; i < 40; ++i) {
    const double h = d * d * d - 2.0 * bb * d + reach_m * bb;
    const double step = h / (3.0 * d * d - 2.0 * bb);
    d -= step;
    if (step <= 1e-12 * d) break;
  }
  const double tau_s = std::sqrt(std::max(0.0, d * d - bb)) / w;
  // inside the step only (its ends are sampled by the metrics' own steps)
  if (tau_s >= tau0_s || tau_s <= tau0_s - dt_s) return first_s;
  return std::min(first_s, ttc_at_s(ww, tau_s, std::sqrt(bb + ww * tau_s * tau_s), reach_m));
}

// The longest step, us, that keeps the path of a point moving on a smooth curve within
// 0.1 mm of its chord (the straight motion at constant speed the step's minima assume)
// while a wheel lags: the chord's deviation is at most a dt^2 / 8 for an acceleration a,
// and the base's (2.5 m/s^2 in a full spin-up) stays under 0.1 mm over 10 ms.
constexpr int64_t kCurvedStepUs = 10000;

// The share of its way to the nearest threshold (or body) a clearance may use in one long
// step, at the most it can close per second. Any share below 1 keeps every threshold
// uncrossed, as the closing speeds are bounds; what is left over is what lets a horizon kept
// from an earlier time stand (keep_quiet_until): a later one ends at least (1 - share) of
// the time since later. 0.5 until 2026-12-17: 0.9 takes 21 % fewer horizons and 7 % fewer
// steps with 6 social-force people walking through the robot (docs/performance.md).
constexpr double kBudgetShare = 0.9;

// The least closing speed, m/s, of a clearance budget a kept quiet horizon may rest on
// (keep_quiet_until): the budget's rounding, some 1e-14 m of distance at this speed, is
// then about 0.01 us, a tenth of the 0.1 us a later horizon gains at the least
constexpr double kKeepClosingMps = 1e-6;

// Calls f(end_us, dt_us) for each step the reference grid takes from t0_us to t1_us: a step
// ends at every multiple of grid_us and of log_us (the log instants cut its steps too) and
// at t1_us.
template <class F>
void for_each_reference_step(int64_t t0_us, int64_t t1_us, int64_t grid_us, int64_t log_us, F f) {
  for (int64_t t = t0_us; t < t1_us;) {
    const int64_t next = std::min({t1_us, (t / grid_us + 1) * grid_us, (t / log_us + 1) * log_us});
    f(next, next - t);
    t = next;
  }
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
      quiet_from_(model.humans.size()),
      reactive_people_(std::any_of(model.humans.begin(), model.humans.end(),
                                   [](const sim::HumanTrack& track) {
                                     return track.spec().model != sim::HumanModelKind::kScripted;
                                   })),
      box_anchor_m_(model.humans.size(), sim::Vec2(0.0, 0.0)),
      box_anchor_dist_m_(model.humans.size(), 0.0) {
  log_row();
}

void WorldDriver::set_reading(int k, std::optional<double> range_m) {
  apply_readings_before(state_.t_us + 1);
  // a deferred world writes the rows up to the clock later: they keep the reading they
  // had, as the reference's rows, written as the world passed them, do
  if (trace_ && state_.t_us < clock_us_) {
    pending_readings_.push_back({clock_us_, k, range_m});
  } else {
    readings_[k] = range_m;
  }
}

void WorldDriver::apply_readings_before(int64_t row_us) {
  size_t kept = 0;
  for (const PendingReading& r : pending_readings_) {
    if (r.t_us < row_us) {
      readings_[r.sensor] = r.range_m;
    } else {
      pending_readings_[kept++] = r;
    }
  }
  pending_readings_.resize(kept);
}

void WorldDriver::log_row() {
  while (next_log_us_ <= state_.t_us) {
    if (trace_ && next_log_us_ == state_.t_us) {
      apply_readings_before(state_.t_us);
      // the arm clearance is worked out here, for the row: the metrics keep only its least
      rows_.push_back(make_trace_row(model_, state_, readings_, metrics_.clearance_m(),
                                     sim::arm_clearance_m(model_, state_)));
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

void WorldDriver::log_rows_within(const sim::WorldState& from) {
  // a row's state is the one a quiet step of its own length from the long step's start
  // reaches, as the untraced run's long step would pass through it; the margin takes the
  // robot's velocity over the reference's last step before the row. Nothing here feeds
  // back into the run: the rows are read off, never stepped on
  while (next_log_us_ < state_.t_us) {
    apply_readings_before(next_log_us_);
    // `from` stepped as the long step moves the world, to the row's instant
    sim::WorldState at = from;
    if (reference_robot_steps_) {
      step_as_reference(at, next_log_us_ - from.t_us);
    } else {
      sim::step(model_, at, next_log_us_ - from.t_us);
    }
    if (slewing_step_) slew_as_reference(from.t_us, from.servo1_deg, from.servo2_deg, at);
    rows_.push_back(make_trace_row(model_, at, readings_, sim::clearance_m(model_, at),
                                   sim::arm_clearance_m(model_, at)));
    // the robot's velocity as the reference's margin takes it: over the reference's own
    // last step before the row (a grid step, or less from the long step's start), not the
    // mean since the start, which differs while a wheel lags or the base turns
    const int64_t v_from_us = std::max(from.t_us, (next_log_us_ - 1) / step_us_ * step_us_);
    const sim::Vec2 v_from_m =
        v_from_us > from.t_us ? robot_stepped_to(from, v_from_us) : from.position;
    const sim::Vec2 robot_v =
        (at.position - v_from_m) / (static_cast<double>(next_log_us_ - v_from_us) * 1e-6);
    if (const double m = metrics_.separation_margin_m(at, robot_v); std::isfinite(m)) {
      rows_.back().ssm_margin_m = m;
    }
    next_log_us_ += log_us_;
  }
}

sim::Vec2 WorldDriver::robot_stepped_to(const sim::WorldState& from, int64_t t_us) const {
  // the robot's half of the long step alone: sim::step and step_as_reference move the robot
  // (sim::step_robot) before the people, reading the people where `from` has them, so its
  // position comes out the same without stepping the people and the contacts
  sim::WorldState& at = robot_scratch_;
  at = from;
  if (reference_robot_steps_) {
    for_each_reference_step(from.t_us, t_us, step_us_, log_us_,
                            [&](int64_t, int64_t sub_us) { sim::step_robot(model_, at, sub_us); });
  } else {
    sim::step_robot(model_, at, t_us - from.t_us);
  }
  return at.position;
}

void WorldDriver::advance_to(int64_t t_us) {
  t_us = std::min(t_us, end_us_);
  if (t_us <= clock_us_) return;
  // a deferred advance: the world is quiet to t_us, so the one step sync() takes later
  // from the world's own time ends in the state the reference's steps reach (the
  // robot stands or translates, the people are where their paths say) and charges the
  // metrics what they would (no threshold is crossed on the way). A traced run defers
  // the same way: the rows that fall inside are read off the long step (log_rows_within)
  if (adaptive_) {
    int64_t until_us = quiet_until_us();
    // a kept bound short of t_us gives way to the world's own horizon
    if (t_us > until_us && quiet_kept_) {
      quiet_until_us_ = -1;
      until_us = quiet_until_us();
    }
    if (t_us <= until_us) {
      clock_us_ = t_us;
      return;
    }
  }
  // the world at the clock keeps the open end quiet_until_us just found for it (a world
  // behind the clock is first brought there, a new state)
  const bool open_known = open_t_us_ == state_.t_us && state_.t_us == clock_us_;
  sync();
  step_to(t_us, open_known);
  clock_us_ = state_.t_us;
}

int64_t WorldDriver::quiet_until_us() {
  // a slewing servo, or a robot moved in the reference's own steps, defers nothing: their
  // long steps must end where the reference's steps do (at each board call), or the servo
  // angles and the pose taken in the reference's steps would round apart
  // (slew_as_reference, step_as_reference)
  if (quiet_until_us_ < 0) {
    quiet_kept_ = quiet_keepable_ = false;
    if (servos_slew() || robot_in_reference_steps()) {
      quiet_until_us_ = state_.t_us;
    } else {
      open_end_us_ = open_quiet_end_us(end_us_, 0);
      open_t_us_ = state_.t_us;
      quiet_until_us_ = stopped_end_us(open_end_us_, end_us_);
    }
  }
  return quiet_until_us_;
}

int64_t WorldDriver::keepable_quiet_until_us() const {
  // the robot at rest only: its pose is then the same bits at every time, and a person held
  // against the base stays held (held_people_end_us)
  const bool at_rest = wheels_still() && !servos_slew();
  return at_rest && quiet_keepable_ && quiet_until_us_ > state_.t_us ? quiet_until_us_ : -1;
}

void WorldDriver::keep_quiet_until(int64_t kept_us) {
  // kept_us = E0, the horizon quiet_until_us found at the world's earlier time t0 (or a
  // bound kept on from one), and nothing the horizon reads changed since but the time and
  // the positions, as the world moved quietly to t1 = now (a board call that changes the
  // robot's motion, the people's pieces or T_r does not keep it). Each of its ends is then
  // no earlier from t1: the pieces' ends are fixed instants (a scripted path's clock runs
  // with the world's); a held person stands, in the same bits, against bodies that do, for
  // the same hold; a clearance budget, the share s (kBudgetShare) of the way to a threshold
  // at a closing speed c, is at most s (t1 - t0) shorter, as each clearance moved at most
  // c (t1 - t0) toward its threshold (the separation margin moves with the edge at a slope
  // of at most 1), so it ends at least (1 - s) (t1 - t0) later, >= 0.1 us: whole
  // microseconds floored keep it no earlier while the budget's rounding stays under 0.1 us
  // (kKeepClosingMps). One end is
  // not monotone: the budget starts at the run's end, stop - t, which the round trip
  // through seconds floors to stop or stop - 1 us by the bits of t, so a horizon of stop at
  // t0 can be the grid point below it at t1. Capping a kept horizon there makes it a lower
  // bound: E1 >= min(E0, grid(stop - 1)). A deferred advance within it is thus one the
  // world's own horizon takes too, and one past it asks for that horizon (advance_to)
  if (kept_us <= state_.t_us) return;
  const int64_t cap_us = std::min(kept_us, (end_us_ - 1) / step_us_ * step_us_);
  if (cap_us <= state_.t_us) return;
  quiet_until_us_ = cap_us;
  quiet_kept_ = true;
}

void WorldDriver::step_to(int64_t t_us, bool open_known) {
  for (bool first = true; state_.t_us < t_us; first = false) {
    const int64_t grid = (state_.t_us / step_us_ + 1) * step_us_;
    int64_t next = std::min({t_us, grid, next_log_us_});
    bool quiet = false;
    if (adaptive_ && next < t_us) {
      // the quiet horizon a deferred advance was taken on holds for this state still. A
      // traced run steps as an untraced one does, so that writing the trace changes no
      // result: its rows' instants do not cut the steps
      // the first step of a state whose open end is known stops it at t_us (the same answer:
      // open_quiet_end_us); any other asks, for an end past the grid step only
      int64_t quiet_us = t_us;
      if (quiet_until_us_ < t_us) {
        quiet_us =
            first && open_known ? stopped_end_us(open_end_us_, t_us) : quiet_end_us(t_us, next);
      }
      if (quiet_us > next) {
        next = quiet_us;
        quiet = true;
        std::copy(state_.humans.begin(), state_.humans.end(), quiet_from_.begin());
        robot_from_ = state_.position;
        heading_from_ = state_.heading_rad;
        slewing_step_ = servos_slew();
        reference_robot_steps_ = robot_in_reference_steps();
        slew_from_ = {state_.t_us, state_.servo1_deg, state_.servo2_deg};
      }
    }
    const int64_t dt = next - state_.t_us;
    // a hook for models that act between the board's calls (faults; an mcu reset or stall
    // model would go here too, and must make quiet_end_us return 0 while it acts)
    if (!faults_.empty()) {
      if (faults_.has_actuator_faults()) faults_.apply_actuators(state_);
      faults_.on_step(state_.t_us, dt);
    }
    // a traced long step over row instants keeps its start to read the rows off
    const bool rows_within = trace_ && quiet && next_log_us_ < next;
    if (rows_within) step_from_ = state_;
    // a robot moved in the reference's own steps has a velocity that varies over the long
    // step: the metrics' samples at its end take the velocity over the last of them, and
    // its time not moving is counted in them
    Metrics::ReferenceSteps steps;
    if (quiet && reference_robot_steps_) {
      steps = step_as_reference(state_, dt);
    } else {
      sim::step(model_, state_, dt);
    }
    if (quiet && slewing_step_) {
      slew_as_reference(slew_from_.t_us, slew_from_.servo1_deg, slew_from_.servo2_deg, state_);
    }
    quiet_until_us_ = -1;
    metrics_.on_step(state_, dt, quiet && reference_robot_steps_ ? &steps : nullptr);
    if (quiet) observe_quiet_step(dt);
    if (rows_within) log_rows_within(step_from_);
    slewing_step_ = reference_robot_steps_ = false;
    if (state_.t_us >= next_log_us_) log_row();
  }
}

int64_t WorldDriver::open_quiet_end_us(int64_t stop_us, int64_t need_us) {
  const RobotMotion robot = robot_motion();
  if (!robot.allowed) return 0;
  return people_open_end_us(stop_us, robot, need_us);
}

int64_t WorldDriver::stopped_end_us(int64_t open_us, int64_t stop_us) const {
  if (open_us == 0) return 0;
  const int64_t t_us = state_.t_us;
  const double stop_s = static_cast<double>(stop_us - t_us) * 1e-6;
  const int64_t end_us = std::min(open_us, t_us + static_cast<int64_t>(std::floor(stop_s * 1e6)));
  if (end_us >= stop_us) return stop_us;
  return end_us / step_us_ * step_us_;
}

int64_t WorldDriver::people_open_end_us(int64_t stop_us, const RobotMotion& robot,
                                        int64_t need_us) {
  const sim::WorldState& s = state_;
  const size_t n = model_.humans.size();
  // each person on one straight piece (of its path, or between two decisions): its chord
  // over the step is its path, and its speed is the piece's (zero while it waits)
  int64_t end_us = robot.max_us < stop_us - s.t_us ? s.t_us + robot.max_us : stop_us;
  piece_speed_mps_.resize(n);
  for (size_t h = 0; h < n; ++h) {
    const PersonPiece piece = person_piece(h);
    if (piece.end_us <= s.t_us) return 0;
    end_us = std::min(end_us, piece.end_us);
    piece_speed_mps_[h] = piece.velocity_mps.norm();
  }
  end_us = held_people_end_us(end_us, robot);
  // an end at or before need_us is of no use to the caller, and every budget below only cuts
  // the end further: past the first one that brings it there, none is looked at. A budget
  // under need_s floors to an end at need_us at most (the margin covers the product's rounding)
  if (need_us > s.t_us && end_us <= need_us) return 0;
  const double need_s =
      need_us > s.t_us ? static_cast<double>(need_us + 1 - s.t_us) * 1e-6 * (1.0 - 1e-9) : 0.0;
  // each clearance may use at most the share kBudgetShare of its way to the nearest
  // threshold. Whether the world is quiet at all does not depend on the budget, and a
  // clearance whose budget reaches past horizon_s cannot end the step before the pieces do
  // (the step ends at the whole microsecond below the budget): such a clearance is passed
  // over, in squares, without its root and division. The margins keep the skip clear of
  // rounding.
  // The stop's own budget, (stop - t) s, is left to stopped_end_us: the end floored from the
  // least of all budgets is the least of the ends floored from each, as x -> floor(x * 1e6)
  // is monotone. That is what lets an open end found with the run's end as the stop serve a
  // nearer stop at the same time: the budgets such a call would skip (below) and this one
  // took all end past the nearer stop's own cap, so the least end is the same
  double budget_s = robot_budget_s(robot, std::numeric_limits<double>::infinity());
  if (budget_s <= 0.0 || budget_s < need_s) return 0;
  const double horizon_s = static_cast<double>(end_us - s.t_us) * 1e-6 * (1.0 + 1e-9) + 2e-6;
  // a gap farther than closing speed times this cannot cut the horizon
  const double reach_s = horizon_s / kBudgetShare;
  bool keepable = true;
  const auto within = [&budget_s, &keepable, need_s](double gap_m, double closing_mps) {
    if (closing_mps <= 0.0) return true;
    if (gap_m <= 0.0) return false;
    keepable = keepable && closing_mps >= kKeepClosingMps;
    budget_s = std::min(budget_s, kBudgetShare * gap_m / closing_mps);
    return budget_s >= need_s;
  };
  for (size_t h = 0; h < n; ++h) {
    const double speed_mps = piece_speed_mps_[h];
    const double r_m = model_.humans[h].radius_m();
    const double edge_m = (s.humans[h] - s.position).norm() - model_.platform.base_radius_m - r_m;
    // a gap of 0 refuses even a person who stands: until the first loop pass ends, the
    // reaction time T_r is the time since the start, so the separation margin moves with
    // the clock itself, at no closing speed (a long step across its sign change would
    // charge the whole step to the sign at its end)
    // the solid-body rule's depth is a threshold too: a base or a person that would press
    // deeper than kContactDepth_m stops (sim::robot_presses_person, allowed_fraction_disc)
    // at a point of the step its length decides. Without it a robot translating into a
    // person in contact left the reference (people_step_fidelity_test's reactive-144: one
    // 535 us step stopped the base where the reference's 274 + 43 us steps moved it 55 um)
    // a way of reach_s times the closing speed or more cannot cut the horizon, so the
    // thresholds' gap is needed only below it (threshold_gap_m then leaves out the margin at
    // speed where the one at rest settles it); the 1 nm keeps it above 0 for a closing
    // speed of 0
    const double base_closing_mps = speed_mps + robot.speed_mps;
    const double enough_m = reach_s * base_closing_mps + 1e-9;
    const double gap_m =
        std::min(metrics_.threshold_gap_m(edge_m, s.t_us, robot.speed_mps, enough_m),
                 std::abs(edge_m + sim::kContactDepth_m));
    if (gap_m <= 0.0 || !within(gap_m, base_closing_mps)) return 0;
    for (size_t j = h + 1; j < n; ++j) {
      const double closing_mps = speed_mps + piece_speed_mps_[j];
      const double rr_m = r_m + model_.humans[j].radius_m();
      const double far_m = reach_s * closing_mps + rr_m + 1e-9;
      if ((s.humans[h] - s.humans[j]).squaredNorm() > far_m * far_m) continue;
      const double pair_m = (s.humans[h] - s.humans[j]).norm() - rr_m;
      if (!within(pair_m, closing_mps)) return 0;
    }
    // a person who stands sets no box's budget; for one who walks, a box beyond its walk over
    // reach_s is passed over in squares, as the pairs are (its squared distance, without the
    // root)
    if (speed_mps <= 0.0 || model_.obstacles.empty()) continue;
    const double box_far_m = reach_s * speed_mps + r_m + 1e-9;
    const sim::Vec2& c = s.humans[h];
    // a person still near enough to its anchor has every box beyond box_far_m (the triangle
    // inequality; the 1 nm covers the roots' rounding) and is passed over without one
    const double spare_m = box_anchor_dist_m_[h] - box_far_m - 1e-9;
    if (spare_m > 0.0 && (c - box_anchor_m_[h]).squaredNorm() < spare_m * spare_m) continue;
    double least_sq_m2 = std::numeric_limits<double>::infinity();
    for (const sim::Box& box : model_.obstacles) {
      const double d_sq_m2 = sim::squared_distance_to_box(box, c);
      least_sq_m2 = std::min(least_sq_m2, d_sq_m2);
      if (d_sq_m2 > box_far_m * box_far_m) continue;
      if (!within(sim::distance_to_box(box, c) - r_m, speed_mps)) return 0;
    }
    box_anchor_m_[h] = c;
    box_anchor_dist_m_[h] = std::sqrt(least_sq_m2);
  }
  // a budget that reaches the end as it stands cannot cut it (nor overflow the cast)
  if (budget_s * 1e6 < static_cast<double>(end_us - s.t_us)) {
    end_us = std::min(end_us, s.t_us + static_cast<int64_t>(std::floor(budget_s * 1e6)));
  }
  quiet_keepable_ = keepable;
  return end_us;
}

int64_t WorldDriver::held_people_end_us(int64_t end_us, const RobotMotion& robot) {
  const sim::WorldState& s = state_;
  const size_t n = model_.humans.size();
  // candidates: reactive people who walk but whose last step was cut at a contact, so that
  // their piece starts where they stand, now (a person cut short stands at the cut)
  held_.assign(n, 0);
  bool any = false;
  for (size_t h = 0; h < n; ++h) {
    const sim::PersonState& p = s.people[h];
    // a piece that starts now is the rare case: asked first
    if (p.piece_from_us != s.t_us) continue;
    held_[h] = piece_speed_mps_[h] > 0.0 &&
               model_.humans[h].spec().model != sim::HumanModelKind::kScripted &&
               p.piece_from_m == s.humans[h] && p.free_m == 0.0;
    any = any || held_[h];
  }
  if (!any) return end_us;
  // the largest set of candidates each held (sim::held_against_disc_s) against a body that
  // stays put: the robot at rest, a person whose piece stands, or another of the set. By
  // induction over the reference's steps, each of them stays where it is to the bit in
  // every step, as in one long step: a pair pressing into each other holds itself
  hold_s_.resize(n);
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t h = 0; h < n; ++h) {
      if (!held_[h]) continue;
      const sim::Vec2& v = s.people[h].command_mps;
      const double r_m = model_.humans[h].radius_m();
      double best_s = 0.0;
      if (robot.speed_mps == 0.0) {
        best_s = sim::held_against_disc_s(s.humans[h], v, r_m, s.position,
                                          model_.platform.base_radius_m);
      }
      for (size_t j = 0; j < n; ++j) {
        if (j == h || (!held_[j] && piece_speed_mps_[j] != 0.0)) continue;
        best_s = std::max(best_s, sim::held_against_disc_s(s.humans[h], v, r_m, s.humans[j],
                                                           model_.humans[j].radius_m()));
      }
      if (best_s <= 0.0) {
        held_[h] = 0;
        changed = true;
      }
      hold_s_[h] = best_s;
    }
  }
  // a held person stands for the step; every hold must last it, so that each one's body
  // stays put for the others
  for (size_t h = 0; h < n; ++h) {
    if (!held_[h]) continue;
    piece_speed_mps_[h] = 0.0;
    end_us = std::min(end_us, s.t_us + static_cast<int64_t>(std::floor(hold_s_[h] * 1e6)));
  }
  return end_us;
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

WorldDriver::RobotMotion WorldDriver::robot_motion() const {
  RobotMotion out;
  const bool still = wheels_still(), servos_still = !servos_slew();
  if (still && servos_still) return out;
  // a slewing arm: its tip is on no chord (slewing_arm_motion). With the base standing a
  // reactive person steers by a robot at rest in both step modes
  if (!servos_still) return slewing_arm_motion(still);
  const WheelSums w = wheel_sums();
  // a base that may turn takes its long steps in the reference's own robot steps
  // (reference_steps_motion): one long step's midpoint heading would leave the reference's
  // 1 ms midpoint steps by about v w^2 dt^3 / 24 (1e-8 m over 10 ms), enough to move a
  // sensed range across a rounding boundary now and then (measured: two of the fidelity
  // test's 200 random scenarios then pinged differently). A translating base's long step
  // is the reference's to rounding: its heading is constant and the lag's mean over a
  // step is exact (world.cpp lag()). Among reactive people, who steer by where the robot
  // is, a lagging wheel's step is taken in the reference's robot steps too
  // (in_reference_steps), so that the pose they see is the reference's to the bit
  if (in_reference_steps(w)) return reference_steps_motion(w.wheels_mps);
  out.speed_mps = 2.0 / 3.0 * w.wheels_mps;
  if (w.lagging) out.max_us = kCurvedStepUs;
  return out;
}

WorldDriver::WheelSums WorldDriver::wheel_sums() const {
  const sim::WorldState& s = state_;
  // each wheel's speed over the step lies between its speed now and its target (the lag
  // is monotone); the base's speed is at most 2/3 of the wheels' summed magnitudes
  // (sim::body_twist)
  const sim::WheelSpeeds& targets_mps = sim::wheel_targets_mps(model_, s);
  WheelSums out;
  for (int i = 0; i < controller::kNumWheels; ++i) {
    const double target = targets_mps[i];
    out.wheels_mps += std::max(std::abs(s.wheel_mps[i]), std::abs(target));
    out.lagging = out.lagging || s.wheel_mps[i] != target;
    out.now_mps += s.wheel_mps[i];
    out.target_mps += target;
  }
  return out;
}

double WorldDriver::robot_budget_s(const RobotMotion& robot, double budget_s) const {
  if (robot.speed_mps <= 0.0) return budget_s;
  // the base may use at most the share kBudgetShare of its way to any box (the people's own
  // rule)
  for (const sim::Box& box : model_.obstacles) {
    const double gap_m = sim::distance_to_box(box, state_.position) - model_.platform.base_radius_m;
    if (gap_m <= 0.0) return 0.0;
    budget_s = std::min(budget_s, kBudgetShare * gap_m / robot.speed_mps);
  }
  return budget_s;
}

void WorldDriver::observe_quiet_step(int64_t dt_us) {
  // each person's chord from quiet_from_ is its path over the step, and so is the base's
  // from robot_from_ and the tip's from where it was then (within what robot_motion
  // allows): the least distance over the step is the least distance of the chord of the
  // person's position relative to each, which moves linearly
  const sim::Vec2 base_d = state_.position - robot_from_;
  const double dt_s = static_cast<double>(dt_us) * 1e-6;
  const sim::Vec2 robot_v = base_d / dt_s;
  const sim::Vec2 zero(0.0, 0.0);
  double clearance_m = std::numeric_limits<double>::infinity(), arm_m = clearance_m;
  double margin_m = clearance_m, ttc_s = clearance_m;
  const double grid_s = static_cast<double>(step_us_) * 1e-6;
  const double least_ttc_s = metrics_.min_time_to_collision_s();
  // the tip's chord keeps within the arm's reach of the base's (both ends of the offset are
  // that long): a person whose chord keeps farther from the base's than the reach plus its
  // radius plus the run's least arm clearance cannot lower that least, and is not measured
  // to the tip. The 1 nm covers the two chords' rounding
  const double least_arm_m = metrics_.min_arm_clearance_m();
  const double reach_m = sim::arm_reach_m(model_, state_) + 1e-9;
  // the tip's ends, for the first person who needs them (most steps: nobody). Its servos
  // stand over a step that does not slew, so it started where they put it on the base's
  // pose then: what sim::arm_tip gave at the start, to the bit
  bool tip_known = false;
  sim::Vec2 tip_from(0.0, 0.0), tip_d(0.0, 0.0);
  for (size_t h = 0; h < model_.humans.size(); ++h) {
    const sim::Vec2 a = quiet_from_[h], d = state_.humans[h] - a;
    const double r_m = model_.humans[h].radius_m();
    const sim::Vec2 q = a - robot_from_, e = d - base_d;
    const sim::Vec2 nearest = q + chord_fraction(q, e, zero) * e;
    const double centre_m = nearest.norm();
    const double edge_m = centre_m - model_.platform.base_radius_m - r_m;
    clearance_m = std::min(clearance_m, edge_m);
    const double toward_mps = centre_m > 0.0 ? robot_v.dot(nearest) / centre_m : 0.0;
    margin_m = std::min(margin_m, metrics_.separation_margin_m(edge_m, toward_mps, state_.t_us));
    if (!slewing_step_ && centre_m - reach_m - r_m < least_arm_m) {
      if (!tip_known) {
        tip_from = sim::arm_tip(model_, state_, robot_from_, heading_from_);
        tip_d = sim::arm_tip(model_, state_) - tip_from;
        tip_known = true;
      }
      arm_m = std::min(arm_m, chord_distance_m(a - tip_from, d - tip_d, zero) - r_m);
    }
    ttc_s = std::min(
        ttc_s, interior_time_to_collision_s(q, e / dt_s, dt_s, grid_s,
                                            model_.platform.base_radius_m + r_m, least_ttc_s));
  }
  if (slewing_step_ && slewing_arm_may_matter()) arm_m = slewing_arm_clearance_m();
  metrics_.observe_between(clearance_m, arm_m, margin_m, ttc_s);
}

bool WorldDriver::wheels_still() const {
  const sim::WorldState& s = state_;
  return s.drive[0] == 0 && s.drive[1] == 0 && s.drive[2] == 0 && s.wheel_mps[0] == 0.0 &&
         s.wheel_mps[1] == 0.0 && s.wheel_mps[2] == 0.0;
}

bool WorldDriver::in_reference_steps(const WheelSums& w) const {
  return w.now_mps != 0.0 || w.target_mps != 0.0 || (reactive_people_ && w.lagging);
}

WorldDriver::RobotMotion WorldDriver::reference_steps_motion(double wheels_mps) const {
  // the long step moves the robot in the reference's own steps (step_as_reference), so
  // its pose is the reference's to the bit as long as the base's per-step checks answer
  // alike: the obstacles do (the positions are the same), a person does while nobody
  // touches the base (robot_presses_person reads the people at the long step's start;
  // the contact threshold's budget then keeps every person off the base over the step)
  const sim::WorldState& s = state_;
  for (size_t h = 0; h < model_.humans.size(); ++h) {
    const double edge_m = (s.humans[h] - s.position).norm() - model_.platform.base_radius_m -
                          model_.humans[h].radius_m();
    if (edge_m <= 0.0) return {false};
  }
  // the step's minima are taken on the chords of the people relative to the base and the
  // tip, which follow arcs: the 10 ms cap keeps their sagitta under 0.1 mm, as for a
  // lagging wheel
  RobotMotion out;
  out.speed_mps = 2.0 / 3.0 * wheels_mps;
  out.max_us = kCurvedStepUs;
  return out;
}

Metrics::ReferenceSteps WorldDriver::step_as_reference(sim::WorldState& s, int64_t dt_us) const {
  const int64_t from_us = s.t_us;
  Metrics::ReferenceSteps steps;
  for_each_reference_step(
      from_us, from_us + dt_us, step_us_, log_us_, [&](int64_t, int64_t sub_us) {
        const sim::Vec2 from_m = s.position;
        const double from_heading_rad = s.heading_rad;
        sim::step_robot(model_, s, sub_us);
        steps.last_from_m = from_m;
        steps.last_dt_us = sub_us;
        if (Metrics::robot_still(from_m, from_heading_rad, s.position, s.heading_rad, sub_us)) {
          steps.still_us += sub_us;
        }
      });
  s.t_us += dt_us;
  sim::step_people(model_, s, dt_us);
  return steps;
}

bool WorldDriver::robot_in_reference_steps() const {
  // still wheels neither turn the base nor lag (the common case, asked at every advance,
  // without the targets' arithmetic)
  return !wheels_still() && in_reference_steps(wheel_sums());
}

bool WorldDriver::servos_slew() const {
  return state_.servo1_deg != state_.servo1_cmd_deg || state_.servo2_deg != state_.servo2_cmd_deg;
}

WorldDriver::RobotMotion WorldDriver::slewing_arm_motion(bool wheels_still) const {
  // with the base moving too the grid stays (its tip's least distance to a person over a
  // long step, taken on the tip's chord, was found 1.26 mm from the reference's: the
  // fidelity test's random-125, under ssm, over the 1 mm the test allows). With the base
  // standing the world is the robot at rest's but for the servo angles, which
  // slew_as_reference keeps the reference's to the bit, and the arm clearance, which
  // slewing_arm_clearance_m samples where the reference does; the controller never reads
  // the angles
  if (!wheels_still) return {false};
  return {};
}

void WorldDriver::slew_as_reference(int64_t from_us, double servo1_deg, double servo2_deg,
                                    sim::WorldState& s) const {
  for_each_reference_step(from_us, s.t_us, step_us_, log_us_, [&](int64_t, int64_t dt_us) {
    sim::slew_servos(model_, s, servo1_deg, servo2_deg, dt_us);
  });
  s.servo1_deg = servo1_deg;
  s.servo2_deg = servo2_deg;
}

bool WorldDriver::slewing_arm_may_matter() const {
  // the tip lies within the arm's length of the base centre, which stands over the step, and
  // each person moves on its chord: a person whose chord keeps farther from the centre than
  // the arm's length plus its radius plus the run's least arm clearance so far cannot bring
  // a sample below that minimum, and observe_between would keep it. The 1 nm covers the
  // rounding of the samples' positions against the chord's
  const sim::WorldState& s = state_;
  const double least_m = metrics_.min_arm_clearance_m();
  const double reach_m = model_.platform.arm_length_m + 1e-9;
  const sim::Vec2 zero(0.0, 0.0);
  for (size_t h = 0; h < model_.humans.size(); ++h) {
    const sim::Vec2 a = quiet_from_[h] - s.position, d = s.humans[h] - quiet_from_[h];
    if (chord_distance_m(a, d, zero) - reach_m - model_.humans[h].radius_m() < least_m) {
      return true;
    }
  }
  return false;
}

double WorldDriver::slewing_arm_clearance_m() const {
  const sim::WorldState& s = state_;
  const double inf = std::numeric_limits<double>::infinity();
  const size_t n = model_.humans.size();
  const int64_t t0_us = slew_from_.t_us, t1_us = s.t_us;
  const double span_us = static_cast<double>(t1_us - t0_us);
  double servo1_deg = slew_from_.servo1_deg, servo2_deg = slew_from_.servo2_deg;
  double best_m = inf;
  for_each_reference_step(t0_us, t1_us, step_us_, log_us_, [&](int64_t end_us, int64_t dt_us) {
    sim::slew_servos(model_, s, servo1_deg, servo2_deg, dt_us);
    if (end_us >= t1_us) return;  // the step's end is the metrics' own sample
    const sim::Vec2 body = sim::arm_tip_body_m(model_, servo1_deg, servo2_deg);
    const sim::Vec2 tip = s.position + sim::to_world(s, s.heading_rad, body);
    const double f = static_cast<double>(end_us - t0_us) / span_us;
    for (size_t h = 0; h < n; ++h) {
      const sim::Vec2 at = quiet_from_[h] + f * (s.humans[h] - quiet_from_[h]);
      best_m = std::min(best_m, (at - tip).norm() - model_.humans[h].radius_m());
    }
  });
  return best_m;
}

sim::Ping WorldDriver::ping(int k) {
  // sensing moves nothing the quiet horizon reads (the random stream and the paths' search
  // hints aside)
  const int64_t kept_us = keepable_quiet_until_us();
  sync();
  sim::Ping p = sim::ping(model_, state_, k);
  faults_.on_ping(model_, state_, k, state_.t_us, p);
  metrics_.on_ping(p, k, state_.t_us);
  keep_quiet_until(kept_us);
  return p;
}

void WorldDriver::command_wheels(const int8_t drive[controller::kNumWheels]) {
  const int64_t kept_us = keepable_quiet_until_us();
  sync();
  bool same = true;
  for (int i = 0; i < controller::kNumWheels; ++i) {
    const auto d = static_cast<int8_t>(controller::clamp_drive(drive[i]));
    same = same && d == state_.drive[i];
    state_.drive[i] = d;
  }
  metrics_.on_wheels(state_.drive.data(), state_.t_us);
  // the drive in force again (the metrics' answer to an intrusion is no threshold)
  if (same) keep_quiet_until(kept_us);
}

void WorldDriver::command_arm(controller::ArmPose pose) {
  const int64_t kept_us = keepable_quiet_until_us();
  sync();
  const double servo1_cmd_deg = std::min<uint8_t>(pose.servo1_deg, 180);
  const double servo2_cmd_deg = std::min<uint8_t>(pose.servo2_deg, 180);
  const bool same =
      servo1_cmd_deg == state_.servo1_cmd_deg && servo2_cmd_deg == state_.servo2_cmd_deg;
  state_.servo1_cmd_deg = servo1_cmd_deg;
  state_.servo2_cmd_deg = servo2_cmd_deg;
  metrics_.on_arm(pose, state_.t_us);
  if (same) keep_quiet_until(kept_us);
}

void WorldDriver::on_loop(int64_t duration_us) {
  const int64_t kept_us = keepable_quiet_until_us();
  sync();
  // a pass that leaves T_r as it was moves no separation margin
  const int64_t reaction_us = metrics_.reaction_time_us(state_.t_us);
  metrics_.on_loop(duration_us);
  if (metrics_.reaction_time_us(state_.t_us) == reaction_us) keep_quiet_until(kept_us);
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
