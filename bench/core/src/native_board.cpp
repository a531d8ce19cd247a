#include "hribench/core/native_board.h"

#include <algorithm>
#include <cmath>

#include "hribench/controller/actuation.h"

namespace hribench::core {

uint32_t NativeBoard::ping_echo_us(uint8_t sensor) {
  if (world_.finished()) return 0;
  // the module senses the world at the end of its trigger pulse; the board learns the
  // echo when the echo line falls, after the burst and the round trip
  const int64_t trigger_us = std::llround(world_.model().sonar.trigger_s * 1e6);
  advance(costs_.ping_setup_us + trigger_us);
  if (down_) return 0;  // the part reset before the trigger fell: no ping
  const sim::Ping p = world_.ping(sensor);
  if (frames_ != nullptr) {
    controller::telemetry::Frame f;
    f.type = controller::telemetry::Type::kPing;
    f.sensor = sensor;
    f.echo_us = controller::telemetry::echo_field(static_cast<uint32_t>(p.echo_us));
    record(f);
  }
  advance(p.duration_us - trigger_us);
  if (down_) return 0;
  world_.set_reading(sensor, p.range_m);
  if (p.range_m && algorithm_.echo_us >= 0) {
    advance(costs_.ping_finish_echo_us);
    if (algorithm_.echo_us > 0) advance(algorithm_.echo_us);
  } else if (p.range_m) {
    advance(std::max<int64_t>(0, costs_.ping_finish_echo_us + algorithm_.echo_us));
  } else {
    advance(std::max<int64_t>(0, costs_.ping_finish_us + algorithm_.silent_ping_us));
  }
  if (down_) return 0;
  // a new sweep's decision is still to come; what the algorithm reads decides whether it
  // computes one (AlgorithmCosts::decide_within_mm)
  const uint16_t range_mm = controller::echo_to_range_mm(static_cast<uint32_t>(p.echo_us));
  if (!swept_ || calls_after_sweep_ > 0) {
    swept_ = true;
    calls_after_sweep_ = 0;
  }
  if (range_mm != 0 && range_mm < algorithm_.decide_within_mm) near_ = true;
  return static_cast<uint32_t>(p.echo_us);
}

int64_t NativeBoard::compute_before(controller::telemetry::Type kind) {
  using controller::telemetry::Type;
  if (!swept_ || calls_after_sweep_ >= 2) return 0;
  const bool computes = algorithm_.decide_within_mm == 0 || near_;
  int64_t us = 0;
  if (calls_after_sweep_ == 0) {
    us = kind == Type::kWheels ? algorithm_.decide_wheels_us
         : kind == Type::kArm  ? algorithm_.decide_arm_us
                               : algorithm_.decide_state_us;
    // a report_state right after the sweep: the decision's charge holds what follows too
    calls_after_sweep_ = kind == Type::kState ? 2 : 1;
  } else {
    us = algorithm_.then_us;
    calls_after_sweep_ = 2;
  }
  if (!computes) return 0;
  if (us > 0) {
    advance(us);
    return 0;
  }
  return us;  // negative: the call's own setup is that much shorter
}

void NativeBoard::begin_pass() {
  swept_ = false;
  near_ = false;
  calls_after_sweep_ = 0;
  if (algorithm_.pass_start_us > 0) advance(algorithm_.pass_start_us);
}

void NativeBoard::set_wheels(const int8_t drive[controller::kNumWheels]) {
  const int64_t early_us = compute_before(controller::telemetry::Type::kWheels);
  advance(std::max<int64_t>(0, costs_.wheels_setup_us + early_us));
  if (down_) return;
  world_.command_wheels(drive);
  if (frames_ != nullptr) {
    controller::telemetry::Frame f;
    f.type = controller::telemetry::Type::kWheels;
    for (int i = 0; i < controller::kNumWheels; ++i) f.drive[i] = drive[i];
    record(f);
  }
  advance(costs_.wheels_us);
}

void NativeBoard::set_arm(controller::ArmPose pose) {
  const int64_t early_us = compute_before(controller::telemetry::Type::kArm);
  advance(std::max<int64_t>(0, costs_.arm_setup_us + early_us));
  if (down_) return;
  const int64_t t_us = world_.now_us();
  // the firmware writes new pulse widths once per frame, servo_latch_us into it; the
  // next frame carries them and the servos know the pose when that pulse ends. A pose
  // set before an earlier one was written replaces it, as in the firmware
  const int64_t frame_us = costs_.servo_frame_us;
  const int64_t write_us = costs_.servo_latch_us;
  const int64_t latch_us =
      ((t_us - frame_origin_us_ + frame_us - write_us) / frame_us + 1) * frame_us +
      frame_origin_us_;
  while (!pending_.empty() && pending_.back().latch_us >= latch_us) pending_.pop_back();
  const controller::ArmPose last = pending_.empty() ? latched_ : pending_.back().pose;
  if (pose == last && pending_.empty()) {
    // the servos already have it: a repeat, which the metrics still see as an answer
    world_.command_arm(pose);
  } else {
    const int64_t pulse_us = std::max(controller::servo_pulse_ticks(pose.servo1_deg),
                                      controller::servo_pulse_ticks(pose.servo2_deg)) /
                             2;
    pending_.push_back({latch_us, latch_us + pulse_us, pose});
  }
  if (frames_ != nullptr) {
    controller::telemetry::Frame f;
    f.type = controller::telemetry::Type::kArm;
    f.arm = pose;
    record(f);
  }
  advance(costs_.arm_us);
}

void NativeBoard::report_state(controller::Phase phase, uint8_t sensor) {
  const int64_t setup_us = std::max<int64_t>(
      0, costs_.state_setup_us + compute_before(controller::telemetry::Type::kState));
  // the frame is stamped setup_us in; one advance for the whole call, as the world's
  // steps end at every advance
  if (frames_ != nullptr && !down_) {
    controller::telemetry::Frame f;
    f.type = controller::telemetry::Type::kState;
    f.phase = phase;
    f.sensor = sensor;
    record(f, setup_us);
  }
  advance(setup_us + costs_.state_us);
}

void NativeBoard::end_pass() {
  // a decision after the sweep that no call followed: charged as one before a State frame
  int64_t early_us = 0;
  if (swept_ && calls_after_sweep_ == 0)
    early_us = compute_before(controller::telemetry::Type::kState);
  // a negative decision comes off the pass's end
  const int64_t end_us = std::max<int64_t>(0, int64_t{algorithm_.pass_end_us} + early_us);
  if (frames_ != nullptr && !down_) {
    controller::telemetry::Frame f;
    f.type = controller::telemetry::Type::kLoop;
    record(f, end_us);
  }
  advance(end_us + costs_.loop_us);
}

void NativeBoard::record(controller::telemetry::Frame f, int64_t in_us) {
  f.t_us = static_cast<uint32_t>(world_.now_us() + in_us);
  frames_->push_back(f);
}

void NativeBoard::advance(int64_t dt_us) {
  if (down_) return;  // the dead firmware's calls take no time
  int64_t end_us = world_.now_us() + dt_us;
  if (mcu_ != nullptr) {
    while (const std::optional<McuEvent> e = mcu_->take_event(world_.now_us(), end_us)) {
      advance_plain(e->t_us);
      if (world_.finished()) return;
      if (e->kind == McuEvent::Kind::kReset) {
        reset_now(e->index);
        return;
      }
      // a stall: the loop hangs with the outputs as they are. The firmware last fed the
      // watchdog at the stall's start (it feeds at every wake-up of its waits), so the
      // watchdog resets the part kWatchdogTimeoutUs later unless the hang ends first
      if (e->stall_us >= kWatchdogTimeoutUs) {
        advance_plain(e->t_us + kWatchdogTimeoutUs);
        if (!world_.finished()) reset_now(e->index);
        return;
      }
      advance_plain(e->t_us + e->stall_us);
      // the call's own time ran on the clock meanwhile: a wait ends when it would have
      end_us = std::max(end_us, world_.now_us());
    }
  }
  advance_plain(end_us);
}

void NativeBoard::reset_now(size_t fault_index) {
  // brown-out or watchdog: the pins go to inputs and the firmware's first act brakes the
  // wheels; Timer1 stops, so a pose not yet on a pulse is lost and the arm holds
  constexpr int8_t kStop[controller::kNumWheels] = {0, 0, 0};
  world_.command_wheels(kStop);
  pending_.clear();
  down_ = true;
  reset_us_ = world_.now_us();
  reset_fault_ = fault_index;
}

Boot NativeBoard::reboot() {
  const Boot b = mcu_->boot(++boots_, reset_us_);
  const int64_t run_us = reset_us_ + b.to_run_us;
  const size_t i = reset_fault_;
  world_.faults().set_window_us(i, std::llround(world_.faults().specs()[i].at_s * 1e6), run_us);
  advance_plain(run_us);
  down_ = false;
  // Timer1 starts with the run LED, its first frame carrying the upright pose that
  // MegaBoard::begin wrote
  frame_origin_us_ = run_us;
  if (latched_ != controller::kArmUpright) {
    const int64_t pulse_us = controller::servo_pulse_ticks(controller::kServoUprightDeg) / 2;
    pending_.push_back({run_us, run_us + pulse_us, controller::kArmUpright});
  }
  return b;
}

void NativeBoard::advance_plain(int64_t end_us) {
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

}  // namespace hribench::core
