// back-off: an example of an algorithm written outside the hribench tree
// (examples/my-algorithm/README.md). Every pass it pings all six sonars, and when the
// nearest reading is inside stop_distance_mm it drives the base straight away from that
// sensor for hold_ms; when nobody is inside, it stops. The arm stays upright.
//
// Freestanding C++14 like every controller algorithm (it is built into the Mega firmware):
// no heap, no standard library, no exceptions.
#ifndef MY_ALGORITHM_BACK_OFF_H_
#define MY_ALGORITHM_BACK_OFF_H_

#include <stdint.h>

#include "hribench/controller/algorithm.h"

namespace my_algorithm {

/// The declared parameters: X(id, "name", "unit", default, min, max, choices, "doc").
#define BACK_OFF_PARAMS(X)                                                             \
  X(kStopDistanceMm, "stop_distance_mm", "mm", 700, 20, 4000, nullptr,                 \
    "a reading below it makes the base back away (the HC-SR04 reads 2 cm to 4 m)")     \
  X(kHoldMs, "hold_ms", "ms", 300, 0, 60000, nullptr,                                  \
    "how long one back-off drives before the next sweep (the motors reach 98% of top " \
    "speed in 4 tau = 0.31 s)")
HRIBENCH_DECLARE_PARAMS(BackOffParam, kBackOffParams, BACK_OFF_PARAMS)

/// Backs the base away from the nearest reading inside stop_distance_mm.
class BackOff final : public hribench::controller::Algorithm {
 public:
  void begin(hribench::controller::Board& board,
             const hribench::controller::ParamValues& params) override;
  void loop(hribench::controller::Board& board) override;

  /// The declared parameters (kBackOffParams).
  static hribench::controller::ParamTable param_table() { return kBackOffParams; }
  /// Their names, units and descriptions.
  static const hribench::controller::ParamText* param_text() { return kBackOffParamsText; }
  // It drives 0 or full drive, chosen by a threshold, so it declares neither mega_costs()
  // nor continuous_drive() and inherits Algorithm's: no arithmetic to charge, and threshold
  // commands, which the native/FIL referee holds exactly. An algorithm that works its drives
  // out from ranges adds `static constexpr bool continuous_drive() { return true; }`
  // (docs/algorithms.md, "What it drives").

 private:
  /// Stops the wheels if they are not already.
  void stop(hribench::controller::Board& board);

  uint16_t stop_distance_mm_ = 700;
  uint16_t hold_ms_ = 300;
  bool moving_ = false;
};

}  // namespace my_algorithm

#endif  // MY_ALGORITHM_BACK_OFF_H_
