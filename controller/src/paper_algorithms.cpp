#include "hribench/controller/paper_algorithms.h"

namespace hribench {
namespace controller {

void PaperReactive::begin(Board& board, const ParamValues& params) {
  params_ = PaperParams::from(params);
  arm_ = kArmUpright;
  for (uint8_t i = 0; i < kNumWheels; ++i) drive_[i] = 0;
  board.set_wheels(drive_);
  board.set_arm(arm_);
  board.report_state(Phase::kIdle, kNumSensors);
}

void PaperReactive::loop(Board& board) {
  bool intrusion = false;
  for (uint8_t k = 0; k < kNumSensors && board.running(); ++k) {
    if (!unsafe(board, k)) continue;
    intrusion = true;
    board.report_state(Phase::kSensing, k);
    respond(board, arm_first_ ? Response::kArm : Response::kBase, k);
    // re-measure the same sensor; answer with the other actuator if still inside
    if (unsafe(board, k)) respond(board, arm_first_ ? Response::kBase : Response::kArm, k);
  }
  if (!intrusion && board.running()) relax(board);
}

bool PaperReactive::unsafe(Board& board, uint8_t sensor) {
  const uint16_t range_mm = echo_to_range_mm(board.ping_echo_us(sensor));
  return range_mm != 0 && range_mm < params_.safe_distance_mm;
}

void PaperReactive::respond(Board& board, Response response, uint8_t sensor) {
  if (response == Response::kArm) {
    move_arm(board, sensor);
  } else {
    move_base(board, sensor);
  }
}

void PaperReactive::move_arm(Board& board, uint8_t sensor) {
  const ArmPose pose = arm_pose_away_from(sensor, params_.arm_mapping);
  if (pose == arm_) return;
  arm_ = pose;
  board.set_arm(arm_);
  board.report_state(Phase::kArmHold, sensor);
  board.wait_ms(params_.arm_hold_ms);
}

void PaperReactive::move_base(Board& board, uint8_t sensor) {
  // the hold is charged every time, not only on a new direction: it is what gives the
  // base distance before the re-measure decides on the second response
  primitive_drive(kAwayFromSensor[sensor], drive_);
  board.set_wheels(drive_);
  board.report_state(Phase::kBaseHold, sensor);
  board.wait_ms(params_.base_hold_ms);
}

void PaperReactive::relax(Board& board) {
  if (drive_[0] != 0 || drive_[1] != 0 || drive_[2] != 0) {
    for (uint8_t i = 0; i < kNumWheels; ++i) drive_[i] = 0;
    board.set_wheels(drive_);
  }
  if (arm_.servo1_deg != kServoUprightDeg || arm_.servo2_deg != kServoUprightDeg) {
    arm_ = kArmUpright;
    board.set_arm(arm_);
  }
  board.report_state(Phase::kIdle, kNumSensors);
}

}  // namespace controller
}  // namespace hribench
