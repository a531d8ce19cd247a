// The robot at rest: wheels stopped, arm upright, the algorithm idle. Every algorithm's
// begin() leaves the robot there (Algorithm::begin), so the sequence is written once.
#ifndef HRIBENCH_CONTROLLER_REST_H_
#define HRIBENCH_CONTROLLER_REST_H_

#include <stdint.h>

#include "hribench/controller/board.h"
#include "hribench/controller/platform.h"

namespace hribench {
namespace controller {

/// Commands the rest pose whatever the robot did before: the wheels to 0, then the arm
/// upright (kArmUpright), then reports Phase::kIdle with no sensor (kNumSensors). Sets the
/// algorithm's record of its last commands, `*arm` and `drive`, to what it commanded.
void rest(Board& board, ArmPose* arm, int8_t drive[kNumWheels]);

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_REST_H_
