// One sweep of all six sonars and the choice of the nearest reading, shared by the
// algorithms that look at every sensor before they act (nearest-first, ssm).
//
// Tie-breaking is defined here, in the controller, so that the native simulator and the
// firmware in the loop do not pick different sensors for a sub-millimetre difference: the
// firmware times the echo line in 0.5 us ticks of Timer5, but an edge that arrives while
// another interrupt runs waits for it, so its echo differs from the simulator's exact one
// by up to about 18 us (3 mm; measured in FIL, docs/fil.md). Two readings within
// kTieToleranceMm of the smallest one are a tie, and a tie goes to the lowest sensor index.
#ifndef HRIBENCH_CONTROLLER_SWEEP_H_
#define HRIBENCH_CONTROLLER_SWEEP_H_

#include <stdint.h>

#include "hribench/controller/board.h"
#include "hribench/controller/platform.h"

namespace hribench {
namespace controller {

/// Readings within this many mm of the smallest reading tie with it: 5 mm is 29 us of echo,
/// above the firmware's usual few us of edge delay, and between the sonar's 3 mm steps (a
/// difference of one step is a tie, of two is not). Two edges delayed the most, one each
/// way, could still move a difference across it; the referee has not met that case.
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
