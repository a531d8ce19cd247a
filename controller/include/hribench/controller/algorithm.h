// The interface a safety algorithm implements, and its parameters.
//
// To add an algorithm: derive from Algorithm in controller/ (freestanding C++14: no heap,
// no STL, no exceptions), and add one line to HRIBENCH_ALGORITHMS in algorithms.h. It then
// runs in the simulator, in sweeps, in the firmware and in firmware-in-the-loop.
#ifndef HRIBENCH_CONTROLLER_ALGORITHM_H_
#define HRIBENCH_CONTROLLER_ALGORITHM_H_

#include <stdint.h>

#include "hribench/controller/board.h"
#include "hribench/controller/platform.h"

namespace hribench {
namespace controller {

/// Parameters shared by every algorithm; a scenario or a serial command sets them.
struct Params {
  /// Safe distance, mm: a reading below it is an intrusion. Paper: 50 cm.
  uint16_t safe_distance_mm = 500;
  /// Wait after commanding a new arm pose, ms. 45 deg at the MG995's 300 deg/s takes
  /// 150 ms; 50 ms margin lets it settle before the re-measure.
  uint16_t arm_hold_ms = 200;
  /// How long the base drives away before the re-measure, ms. The motors reach 99.8% of
  /// top speed after 6 tau = 0.47 s, so a 0.5 s hold gains about 8.6 cm.
  uint16_t base_hold_ms = 500;
  /// Sensor-to-arm-pose mapping.
  ArmMapping arm_mapping = ArmMapping::kGeometric;
};

/// Field-by-field equality. (Written out: C++14 has no defaulted comparisons.)
inline bool operator==(const Params& a, const Params& b) {
  return a.safe_distance_mm == b.safe_distance_mm && a.arm_hold_ms == b.arm_hold_ms &&
         a.base_hold_ms == b.base_hold_ms && a.arm_mapping == b.arm_mapping;
}
/// Not operator==.
inline bool operator!=(const Params& a, const Params& b) {
  return !(a == b);
}

/// A reactive safety algorithm. The host (firmware main loop or simulator) calls begin()
/// once and then loop() again and again; loop() may block through the Board.
class Algorithm {
 public:
  /// Resets all state and applies `params`; leaves the robot at rest with the arm upright.
  virtual void begin(Board& board, const Params& params) = 0;
  /// One pass of the main loop.
  virtual void loop(Board& board) = 0;

 protected:
  ~Algorithm() = default;
};

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_ALGORITHM_H_
