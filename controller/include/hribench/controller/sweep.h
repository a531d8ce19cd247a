// One sweep of all six sonars and the choice of the nearest reading, shared by the
// algorithms that look at every sensor before they act (nearest-first, ssm).
//
// Tie-breaking is defined here, in the controller, so that the native simulator and the
// firmware in the loop cannot pick different sensors: their echo times differ by a few
// microseconds (the firmware times the echo line in 4 us steps, the simulator's echo is
// exact), which is under a millimetre of range. Two readings within kTieToleranceMm of the
// smallest one are a tie, and a tie goes to the lowest sensor index.
#ifndef HRIBENCH_CONTROLLER_SWEEP_H_
#define HRIBENCH_CONTROLLER_SWEEP_H_

#include <stdint.h>

#include "hribench/controller/board.h"
#include "hribench/controller/platform.h"

namespace hribench {
namespace controller {

/// Readings within this many mm of the smallest reading tie with it: 5 mm is 29 us of echo,
/// seven times the firmware's 4 us timing step, and under the sonar's 3 mm resolution plus
/// its noise, so no difference the two sides cannot share decides the choice.
constexpr uint16_t kTieToleranceMm = 5;

/// Range given to a sensor that heard nothing (no echo, or a dropout): the HC-SR04's rated
/// 4 m, so "nothing heard" reads as free space.
constexpr uint16_t kFreeRangeMm = 4000;

/// The ranges of one sweep, mm, by sensor; kFreeRangeMm where nothing was heard.
struct SweepRanges {
  uint16_t range_mm[kNumSensors];
};

/// Pings sensors 0..5 in order and fills `out`. Stops early (leaving the rest at
/// kFreeRangeMm) once board.running() is false.
void sweep_all(Board& board, SweepRanges* out);

/// The sensor with the smallest range: among the readings within kTieToleranceMm of the
/// smallest, the lowest index.
uint8_t nearest_sensor(const SweepRanges& s);

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_SWEEP_H_
