#include "hribench/core/runner.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "hribench/controller/algorithms.h"
#include "hribench/controller/telemetry.h"

namespace hribench::core {
namespace {

int64_t to_us(double s) {
  return std::llround(s * 1e6);
}

/// The controller's Board on the simulated world: each call that takes time on a Mega
/// advances the world by that time (kFirmwareCosts), and a new arm pose reaches the servos
/// as it does from the firmware's Timer1: at the end of the first 50 Hz pulse of the new
/// width.
class NativeBoard final : public controller::Board {
 public:
  explicit NativeBoard(WorldDriver& world) : world_(world) {}

  uint32_t now_us() override { return static_cast<uint32_t>(world_.now_us()); }

  uint32_t ping_echo_us(uint8_t sensor) override {
    if (world_.finished()) return 0;
    // the module senses the world at the end of its trigger pulse; the board learns the
    // echo when the echo line falls, after the burst and the round trip
    const int64_t trigger_us = to_us(world_.model().sonar.trigger_s);
    advance(kFirmwareCosts.ping_setup_us + trigger_us);
    const sim::Ping p = sim::ping(world_.model(), world_.state(), sensor);
    world_.metrics().on_ping(p);
    advance(p.duration_us - trigger_us);
    world_.set_reading(sensor, p.range_m);
    advance(p.range_m ? kFirmwareCosts.ping_finish_echo_us : kFirmwareCosts.ping_finish_us);
    return static_cast<uint32_t>(p.echo_us);
  }

  void set_wheels(const int8_t drive[controller::kNumWheels]) override {
    advance(kFirmwareCosts.wheels_setup_us);
    world_.command_wheels(drive);
    advance(kFirmwareCosts.wheels_us);
  }

  void set_arm(controller::ArmPose pose) override {
    advance(kFirmwareCosts.arm_setup_us);
    const int64_t t_us = world_.now_us();
    // the firmware writes new pulse widths once per frame, servo_latch_us into it; the
    // next frame carries them and the servos know the pose when that pulse ends. A pose
    // set before an earlier one was written replaces it, as in the firmware
    const int64_t frame_us = kFirmwareCosts.servo_frame_us;
    const int64_t write_us = kFirmwareCosts.servo_latch_us;
    const int64_t latch_us = ((t_us + frame_us - write_us) / frame_us + 1) * frame_us;
    while (!pending_.empty() && pending_.back().latch_us >= latch_us) pending_.pop_back();
    const controller::ArmPose last = pending_.empty() ? latched_ : pending_.back().pose;
    if (same_pose(pose, last) && pending_.empty()) {
      // the servos already have it: a repeat, which the metrics still see as an answer
      world_.command_arm(pose);
    } else {
      const int64_t pulse_us = std::max(controller::servo_pulse_ticks(pose.servo1_deg),
                                        controller::servo_pulse_ticks(pose.servo2_deg)) /
                               2;
      pending_.push_back({latch_us, latch_us + pulse_us, pose});
    }
    advance(kFirmwareCosts.arm_us);
  }

  void wait_ms(uint16_t ms) override { advance(int64_t{ms} * 1000); }

  void report_state(controller::Phase /*phase*/, uint8_t /*sensor*/) override {
    advance(kFirmwareCosts.state_setup_us + kFirmwareCosts.state_us);
  }

  bool running() override { return !world_.finished(); }

  /// Advances the world by dt_us, handing the servos each pose when its pulse ends.
  void advance(int64_t dt_us) {
    const int64_t end_us = world_.now_us() + dt_us;
    // a pulse that would end with the run is not seen, as in firmware-in-the-loop
    while (!pending_.empty() && pending_.front().apply_us <= end_us &&
           pending_.front().apply_us < world_.end_us()) {
      const PendingPose p = pending_.front();
      pending_.pop_front();
      world_.advance_to(p.apply_us);
      latched_ = p.pose;
      world_.command_arm(p.pose);
    }
    world_.advance_to(end_us);
  }

 private:
  struct PendingPose {
    int64_t latch_us;  ///< Frame start that latches the pose.
    int64_t apply_us;  ///< End of that frame's pulse: the servos act on it.
    controller::ArmPose pose;
  };

  static bool same_pose(controller::ArmPose a, controller::ArmPose b) {
    return a.servo1_deg == b.servo1_deg && a.servo2_deg == b.servo2_deg;
  }

  WorldDriver& world_;
  std::deque<PendingPose> pending_;
  controller::ArmPose latched_ = controller::kArmUpright;
};

}  // namespace

WorldDriver::WorldDriver(const Scenario& scenario, const sim::WorldModel& model, bool trace)
    : model_(model),
      state_(sim::make_state(model, scenario.seed)),
      metrics_(model, scenario.robot.safe_distance_m),
      end_us_(to_us(scenario.duration_s)),
      step_us_(std::max<int64_t>(1, to_us(model.max_step_s))),
      log_us_(std::max<int64_t>(1, to_us(scenario.log_period_s))),
      next_log_us_(0) {
  if (trace) trace_.emplace(model.humans.size());
  log_row();
}

void WorldDriver::log_row() {
  while (next_log_us_ <= state_.t_us) {
    if (trace_ && next_log_us_ == state_.t_us) {
      trace_->row(model_, state_, readings_, metrics_.clearance_m(), metrics_.arm_clearance_m());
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
    sim::step(model_, state_, dt);
    metrics_.on_step(state_, dt);
    if (state_.t_us >= next_log_us_) log_row();
  }
}

void WorldDriver::command_wheels(const int8_t drive[controller::kNumWheels]) {
  for (int i = 0; i < controller::kNumWheels; ++i) {
    state_.drive[i] = std::clamp<int8_t>(drive[i], -controller::kFullDrive, controller::kFullDrive);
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
  out.safe_distance_m = scenario.robot.safe_distance_m;
  out.summary = metrics_.finish(state_);
  if (trace_) out.trace_csv = trace_->text();
  out.events = metrics_.events();
  return out;
}

RunOutput run_native(const Scenario& scenario, bool trace) {
  const sim::WorldModel model = scenario.world_model();
  WorldDriver world(scenario, model, trace);
  NativeBoard board(world);
  controller::AlgorithmSet algorithms;
  controller::Algorithm& algorithm = algorithms.get(scenario.robot.algorithm);
  algorithm.begin(board, scenario.params());
  while (!world.finished()) {
    const int64_t start_us = world.now_us();
    algorithm.loop(board);
    board.advance(kFirmwareCosts.loop_us);
    // the loop's own cost keeps even a pass that neither pings nor waits from taking no
    // simulated time, so the run always ends
    static_assert(kFirmwareCosts.loop_us > 0);
    if (!world.finished()) world.metrics().on_loop(world.now_us() - start_us);
  }
  return world.finish(scenario);
}

}  // namespace hribench::core
