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
  const sim::Ping p = world_.ping(sensor);
  advance(p.duration_us - trigger_us);
  world_.set_reading(sensor, p.range_m);
  advance(p.range_m ? costs_.ping_finish_echo_us : costs_.ping_finish_us);
  return static_cast<uint32_t>(p.echo_us);
}

void NativeBoard::set_wheels(const int8_t drive[controller::kNumWheels]) {
  advance(costs_.wheels_setup_us);
  world_.command_wheels(drive);
  advance(costs_.wheels_us);
}

void NativeBoard::set_arm(controller::ArmPose pose) {
  advance(costs_.arm_setup_us);
  const int64_t t_us = world_.now_us();
  // the firmware writes new pulse widths once per frame, servo_latch_us into it; the
  // next frame carries them and the servos know the pose when that pulse ends. A pose
  // set before an earlier one was written replaces it, as in the firmware
  const int64_t frame_us = costs_.servo_frame_us;
  const int64_t write_us = costs_.servo_latch_us;
  const int64_t latch_us = ((t_us + frame_us - write_us) / frame_us + 1) * frame_us;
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
  advance(costs_.arm_us);
}

void NativeBoard::report_state(controller::Phase /*phase*/, uint8_t /*sensor*/) {
  advance(costs_.state_setup_us + costs_.state_us);
}

void NativeBoard::advance(int64_t dt_us) {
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

}  // namespace hribench::core
