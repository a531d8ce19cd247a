// nearest-first: sweep all six sensors, then answer the nearest intrusion.
//
// The paper's algorithms answer the first sensor in sweep order that reads inside the safe
// distance, so with two intrusions the lower-numbered sensor wins whatever its range
// (docs/coverage.md). nearest-first reads all six first and answers only the nearest
// (ties: sweep.h, lowest index within 5 mm), with the paper's responses: a first response,
// a re-measure of that sensor, and the second response if it still reads inside. The order
// of the two responses is a declared choice (`order`, arm-first by default). As in the
// paper's algorithms the reaction holds until a full sweep finds nobody inside; then the
// wheels stop and the arm returns upright.
#ifndef HRIBENCH_CONTROLLER_NEAREST_FIRST_H_
#define HRIBENCH_CONTROLLER_NEAREST_FIRST_H_

#include <stdint.h>

#include "hribench/controller/algorithm.h"
#include "hribench/controller/sweep.h"

namespace hribench {
namespace controller {

/// nearest-first's parameters: the paper's four (same defaults and ranges, docs/algorithms.md)
/// and the order of the two responses.
#define HRIBENCH_NEAREST_FIRST_PARAMS(X)                                             \
  X(kSafeDistanceMm, "safe_distance_mm", "mm", 500, 20, 4000, nullptr,               \
    "a reading below it is an intrusion the algorithm answers (paper: 50 cm)")       \
  X(kArmHoldMs, "arm_hold_ms", "ms", 200, 0, 60000, nullptr,                         \
    "wait after a new arm pose before re-measuring (as the paper algorithms)")       \
  X(kBaseHoldMs, "base_hold_ms", "ms", 500, 0, 60000, nullptr,                       \
    "how long a base move drives before re-measuring (as the paper algorithms)")     \
  X(kArmMapping, "arm_mapping", "", 0, 0, 1, "geometric|paper",                      \
    "the arm pose for the sensor that read the intrusion: geometric (tilt straight " \
    "away) or paper (Table II)")                                                     \
  X(kOrder, "order", "", 0, 0, 1, "arm-first|base-first",                            \
    "which actuator answers first: the arm (as Algorithm 1) or the base (Algorithm 2)")
HRIBENCH_DECLARE_PARAMS(NearestFirstParam, kNearestFirstParams, HRIBENCH_NEAREST_FIRST_PARAMS)

/// Sweep all six, answer the nearest reading inside the safe distance.
class NearestFirst final : public Algorithm {
 public:
  void begin(Board& board, const ParamValues& params) override;
  void loop(Board& board) override;

  /// The declared parameters (kNearestFirstParams).
  static ParamTable param_table() { return kNearestFirstParams; }
  /// Their names, units and descriptions.
  static const ParamText* param_text() { return kNearestFirstParamsText; }
  /// Its time on the Mega against the shared per-call costs (algorithm_costs.h), measured
  /// in FIL (tests/fil/fil_costs_test.cpp, docs/timing.md "What an algorithm's arithmetic
  /// costs"): less, not more. Its sweep (sweep_all) stores a reading and goes on, where the
  /// paper's loops compare each with the threshold, so each ping is about 1.4 us shorter
  /// (silent -1.4 us, 325 pings; with an echo -1.5 us, 82), and its report_state after the
  /// sweep comes 9.3 us sooner (85 passes). Per pass a few us, but an idle pass of six
  /// pings and a report was charged 18 us too long (67 passes), and the native clock ran
  /// 1.42 ms behind at 16.1 s of paper-s1 with noise (docs/fil.md, "Why nearest-first
  /// disagreed with noise"); with these -3.3 us.
  static AlgorithmCosts mega_costs(const ParamValues& /*params*/) {
    AlgorithmCosts c;
    c.silent_ping_us = -1;
    c.echo_us = -1;
    c.decide_state_us = -9;
    return c;
  }

 private:
  /// Reads `sensor` once more; whether it is still inside the safe distance.
  bool still_inside(Board& board, uint8_t sensor);
  /// Tilts the arm away from `sensor` (and waits for it) unless it is already there.
  void move_arm(Board& board, uint8_t sensor);
  /// Drives the base away from `sensor` for the base hold.
  void move_base(Board& board, uint8_t sensor);
  /// Stops the wheels and sets the arm upright, if they are not already.
  void relax(Board& board);

  uint16_t safe_distance_mm_ = 500;
  uint16_t arm_hold_ms_ = 200;
  uint16_t base_hold_ms_ = 500;
  ArmMapping mapping_ = ArmMapping::kGeometric;
  bool arm_first_ = true;
  ArmPose arm_ = kArmUpright;
  int8_t drive_[kNumWheels] = {0, 0, 0};
};

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_NEAREST_FIRST_H_
