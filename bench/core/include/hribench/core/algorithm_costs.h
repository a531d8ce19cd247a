// What an algorithm's own arithmetic costs the Mega in a loop pass, between its Board calls:
// the part of the firmware's time that core::FirmwareCosts (the calls themselves) leaves
// out. Measured per algorithm on the firmware ELF in firmware-in-the-loop
// (tests/fil/fil_costs_test.cpp, docs/timing.md "What an algorithm's arithmetic costs");
// the native board charges it where the firmware spends it, so the controller library
// never reads a clock for it.
#ifndef HRIBENCH_CORE_ALGORITHM_COSTS_H_
#define HRIBENCH_CORE_ALGORITHM_COSTS_H_

#include <cstdint>

#include "hribench/controller/algorithms.h"
#include "hribench/controller/params.h"

namespace hribench::core {

/// One algorithm's arithmetic per loop pass, us at 16 MHz; every field 0 (the default) for
/// an algorithm whose arithmetic is within the per-call costs (the paper's two and
/// nearest-first: their compare-with-a-threshold glue is in FirmwareCosts, measured on
/// them). The decision is what a sweep-then-act algorithm computes between its last ping
/// and its next call; the native board charges it before that call, by the call's kind,
/// because what follows tells what was computed (ssm works out a flee direction only when
/// it moves; a report_state right after the sweep means potential-field made no new
/// command, and its arm direction is in that charge too).
struct AlgorithmCosts {
  int64_t pass_start_us = 0;     ///< From loop()'s start to its first call.
  int64_t decide_wheels_us = 0;  ///< Last ping to a set_wheels.
  int64_t decide_arm_us = 0;     ///< Last ping to a set_arm.
  int64_t decide_state_us = 0;   ///< Last ping to a report_state.
  int64_t then_us = 0;           ///< Before the call after that one (after a wheels or arm).
  int64_t pass_end_us = 0;       ///< From the pass's last call to the end of loop().
  /// When > 0: the decision and `then_us` are made only in a pass in which some reading
  /// was under this range, mm, and cost nothing otherwise (potential-field: its influence
  /// distance; with nobody inside it skips the field's sums and the inverse kinematics).
  uint32_t decide_within_mm = 0;
};

/// The measured costs of the built-in algorithm `id` run with `params` (an algorithm from
/// outside the tree, or one not measured: all 0).
AlgorithmCosts algorithm_costs(controller::AlgorithmId id, const controller::ParamValues& params);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_ALGORITHM_COSTS_H_
