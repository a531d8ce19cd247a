#include "hribench/core/world_driver.h"

#include <algorithm>
#include <cmath>

#include "hribench/controller/actuation.h"
#include "hribench/controller/algorithms.h"

namespace hribench::core {
namespace {

int64_t to_us(double s) {
  return std::llround(s * 1e6);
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
      next_log_us_(0) {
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
  while (state_.t_us < t_us) {
    const int64_t grid = (state_.t_us / step_us_ + 1) * step_us_;
    const int64_t next = std::min({t_us, grid, next_log_us_});
    const int64_t dt = next - state_.t_us;
    if (!faults_.empty()) {
      if (faults_.has_actuator_faults()) faults_.apply_actuators(state_);
      faults_.on_step(state_.t_us, dt);
    }
    sim::step(model_, state_, dt);
    metrics_.on_step(state_, dt);
    if (state_.t_us >= next_log_us_) log_row();
  }
}

sim::Ping WorldDriver::ping(int k) {
  sim::Ping p = sim::ping(model_, state_, k);
  faults_.on_ping(model_, state_, k, state_.t_us, p);
  metrics_.on_ping(p, k, state_.t_us);
  return p;
}

void WorldDriver::command_wheels(const int8_t drive[controller::kNumWheels]) {
  for (int i = 0; i < controller::kNumWheels; ++i) {
    state_.drive[i] = static_cast<int8_t>(controller::clamp_drive(drive[i]));
  }
  metrics_.on_wheels(state_.drive.data(), state_.t_us);
}

void WorldDriver::command_arm(controller::ArmPose pose) {
  state_.servo1_cmd_deg = std::min<uint8_t>(pose.servo1_deg, 180);
  state_.servo2_cmd_deg = std::min<uint8_t>(pose.servo2_deg, 180);
  metrics_.on_arm(pose, state_.t_us);
}

RunOutput WorldDriver::finish(const Scenario& scenario) {
  advance_to(end_us_);
  RunOutput out;
  out.scenario = scenario.name;
  out.algorithm = controller::algorithm_name(scenario.robot.algorithm);
  out.seed = scenario.seed;
  out.safe_distance_m = scenario.metrics.safe_distance_m;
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
