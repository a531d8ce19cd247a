// The interface a safety algorithm implements, and its parameters.
//
// To add an algorithm: derive from Algorithm in controller/ (freestanding C++14: no heap,
// no STL, no exceptions), declare its parameters next to the class (params.h), and add one
// hribench_algorithm() line to controller/algorithms.cmake (docs/algorithms.md; an
// algorithm outside the tree: HRIBENCH_USER_ALGORITHMS). It then runs in the simulator, in sweeps,
// in the firmware and in firmware-in-the-loop, and its parameters are scenario keys
// (robot.params.NAME), --param NAME=VALUE, sweep paths and Config frame entries. An
// algorithm whose own arithmetic takes measurable time on the Mega declares it too
// (mega_costs below), so the simulator charges it as the firmware spends it, and one that
// computes its drives from ranges says so (continuous_drive below).
#ifndef HRIBENCH_CONTROLLER_ALGORITHM_H_
#define HRIBENCH_CONTROLLER_ALGORITHM_H_

#include <stdint.h>

#include "hribench/controller/algorithm_costs.h"
#include "hribench/controller/board.h"
#include "hribench/controller/params.h"
#include "hribench/controller/platform.h"

namespace hribench {
namespace controller {

/// A reactive safety algorithm. The host (firmware main loop or simulator) calls begin()
/// once and then loop() again and again; loop() may block through the Board.
class Algorithm {
 public:
  /// Resets all state and applies `params`: every parameter of the algorithm's own table,
  /// by id, each within its range (the host and the firmware check that before the call).
  /// Leaves the robot at rest with the arm upright.
  virtual void begin(Board& board, const ParamValues& params) = 0;
  /// One pass of the main loop.
  virtual void loop(Board& board) = 0;

  /// What its own arithmetic costs the Mega per pass when run with `params`
  /// (algorithm_costs.h): none, unless the derived class declares a static function of
  /// this name and signature, which hides this one. The registry reads it by class
  /// (algorithm_costs() in algorithms.h); the firmware never calls it.
  static AlgorithmCosts mega_costs(const ParamValues& /*params*/) { return AlgorithmCosts(); }

  /// Whether it commands continuous drives (any value in [-kFullDrive, kFullDrive], worked
  /// out from ranges) rather than threshold commands (0 or full drive, chosen by comparing a
  /// reading with a threshold): false, unless the derived class declares a static function
  /// of this name returning true, which hides this one. It decides how closely the
  /// native/FIL referee holds the algorithm (docs/fil.md, "Tolerance for continuous
  /// algorithms") and what `hribench algorithms` says it drives. The registry reads it by
  /// class (algorithm_continuous() in algorithms.h); the firmware never calls it.
  static constexpr bool continuous_drive() { return false; }

 protected:
  ~Algorithm() = default;
};

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_ALGORITHM_H_
