#include "back_off.h"

namespace my_algorithm {

namespace ctl = hribench::controller;

void BackOff::begin(ctl::Board& board, const ctl::ParamValues& params) {
  stop_distance_mm_ =
      static_cast<uint16_t>(params.value[static_cast<uint8_t>(BackOffParam::kStopDistanceMm)]);
  hold_ms_ = static_cast<uint16_t>(params.value[static_cast<uint8_t>(BackOffParam::kHoldMs)]);
  moving_ = true;  // so that stop() commands the wheels once
  stop(board);
  board.set_arm(ctl::kArmUpright);
  board.report_state(ctl::Phase::kIdle, ctl::kNumSensors);
}

void BackOff::loop(ctl::Board& board) {
  // the nearest reading inside the stop distance; on a tie the lower sensor index wins
  uint8_t nearest = ctl::kNumSensors;
  uint16_t nearest_mm = stop_distance_mm_;
  for (uint8_t k = 0; k < ctl::kNumSensors && board.running(); ++k) {
    const uint16_t range_mm = ctl::echo_to_range_mm(board.ping_echo_us(k));
    if (range_mm != 0 && range_mm < nearest_mm) {
      nearest = k;
      nearest_mm = range_mm;
    }
  }
  if (!board.running()) return;
  if (nearest == ctl::kNumSensors) {
    stop(board);
    board.report_state(ctl::Phase::kIdle, ctl::kNumSensors);
    return;
  }
  int8_t drive[ctl::kNumWheels];
  ctl::primitive_drive(ctl::kAwayFromSensor[nearest], drive);
  board.set_wheels(drive);
  moving_ = true;
  board.report_state(ctl::Phase::kBaseHold, nearest);
  board.wait_ms(hold_ms_);
}

void BackOff::stop(ctl::Board& board) {
  if (!moving_) return;
  const int8_t still[ctl::kNumWheels] = {0, 0, 0};
  board.set_wheels(still);
  moving_ = false;
}

}  // namespace my_algorithm
