#include "hribench/controller/nearest_first.h"

namespace hribench {
namespace controller {

namespace {
int32_t value(const ParamValues& v, NearestFirstParam id) {
  return v.value[static_cast<uint8_t>(id)];
}
}  // namespace

void NearestFirst::begin(Board& board, const ParamValues& params) {
  safe_distance_mm_ = static_cast<uint16_t>(value(params, NearestFirstParam::kSafeDistanceMm));
  arm_hold_ms_ = static_cast<uint16_t>(value(params, NearestFirstParam::kArmHoldMs));
  base_hold_ms_ = static_cast<uint16_t>(value(params, NearestFirstParam::kBaseHoldMs));
  mapping_ = static_cast<ArmMapping>(value(params, NearestFirstParam::kArmMapping));
  arm_first_ = value(params, NearestFirstParam::kOrder) == 0;
  arm_ = kArmUpright;
  for (uint8_t i = 0; i < kNumWheels; ++i) drive_[i] = 0;
  board.set_wheels(drive_);
  board.set_arm(arm_);
  board.report_state(Phase::kIdle, kNumSensors);
}

void NearestFirst::loop(Board& board) {
  SweepRanges s;
  sweep_all(board, &s);
  if (!board.running()) return;
  const uint8_t k = nearest_sensor(s);
  if (s.range_mm[k] >= safe_distance_mm_) {
    relax(board);
    return;
  }
  board.report_state(Phase::kSensing, k);
  if (arm_first_) {
    move_arm(board, k);
  } else {
    move_base(board, k);
  }
  // re-measure the same sensor; answer with the other actuator if still inside
  if (!board.running() || !still_inside(board, k)) return;
  if (arm_first_) {
    move_base(board, k);
  } else {
    move_arm(board, k);
  }
}

bool NearestFirst::still_inside(Board& board, uint8_t sensor) {
  const uint16_t range_mm = echo_to_range_mm(board.ping_echo_us(sensor));
  return range_mm != 0 && range_mm < safe_distance_mm_;
}

void NearestFirst::move_arm(Board& board, uint8_t sensor) {
  const ArmPose pose = arm_pose_away_from(sensor, mapping_);
  if (pose == arm_) return;
  arm_ = pose;
  board.set_arm(arm_);
  board.report_state(Phase::kArmHold, sensor);
  board.wait_ms(arm_hold_ms_);
}

void NearestFirst::move_base(Board& board, uint8_t sensor) {
  primitive_drive(kAwayFromSensor[sensor], drive_);
  board.set_wheels(drive_);
  board.report_state(Phase::kBaseHold, sensor);
  board.wait_ms(base_hold_ms_);
}

void NearestFirst::relax(Board& board) {
  if (drive_[0] != 0 || drive_[1] != 0 || drive_[2] != 0) {
    for (uint8_t i = 0; i < kNumWheels; ++i) drive_[i] = 0;
    board.set_wheels(drive_);
  }
  if (arm_ != kArmUpright) {
    arm_ = kArmUpright;
    board.set_arm(arm_);
  }
  board.report_state(Phase::kIdle, kNumSensors);
}

}  // namespace controller
}  // namespace hribench
