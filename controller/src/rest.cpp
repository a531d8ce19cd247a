#include "hribench/controller/rest.h"

namespace hribench {
namespace controller {

void rest(Board& board, ArmPose* arm, int8_t drive[kNumWheels]) {
  *arm = kArmUpright;
  for (uint8_t i = 0; i < kNumWheels; ++i) drive[i] = 0;
  board.set_wheels(drive);
  board.set_arm(*arm);
  board.report_state(Phase::kIdle, kNumSensors);
}

}  // namespace controller
}  // namespace hribench
