// What an algorithm's own arithmetic costs the Mega in a loop pass, between its Board calls:
// the part of the firmware's time that the per-call costs (core::FirmwareCosts) leave out.
// Each algorithm declares its own beside its class (Algorithm::mega_costs); the registry
// hands them out by id (algorithm_costs() in algorithms.h) and the native board charges
// them where the firmware spends them, so the controller never reads a clock for them.
// Measured per algorithm on the firmware ELF in firmware-in-the-loop
// (tests/fil/fil_costs_test.cpp, docs/timing.md "What an algorithm's arithmetic costs").
// Plain data: the firmware never reads it, and the linker drops it from the Mega's build.
#ifndef HRIBENCH_CONTROLLER_ALGORITHM_COSTS_H_
#define HRIBENCH_CONTROLLER_ALGORITHM_COSTS_H_

#include <stdint.h>

namespace hribench {
namespace controller {

/// One algorithm's arithmetic per loop pass, us at 16 MHz; every field 0 (the default) for
/// an algorithm whose arithmetic is within the per-call costs (the paper's two: their
/// compare-with-a-threshold glue is in FirmwareCosts, measured on them). The decision is
/// what a sweep-then-act algorithm computes between its last ping and its next call; the
/// native board charges it before that call, by the call's kind, because what follows
/// tells what was computed (ssm works out a flee direction only when it moves; a
/// report_state right after the sweep means potential-field made no new command, and its
/// arm direction is in that charge too).
///
/// The shared per-call costs are means, so an algorithm whose glue around a call is
/// shorter than theirs is charged too much: the ping and decision fields are signed for
/// that. A negative one comes off the call's own charge (FirmwareCosts' ping finishes, or
/// the next call's `*_setup_us`), never below 0. nearest-first's are
/// (nearest_first.h): the few us a pass are small, but they add up on the clock over a run
/// and decide whether a ping falls before or after a person enters a cone.
struct AlgorithmCosts {
  uint32_t pass_start_us = 0;  ///< From loop()'s start to its first call.
  /// After each ping that heard an echo, before the next call, signed: the algorithm's own
  /// use of the reading beyond the range conversion (FirmwareCosts::ping_finish_echo_us).
  int32_t echo_us = 0;
  /// After each ping that heard nothing, signed: the algorithm's own glue from the echo
  /// line's fall to its next call, against the mean in FirmwareCosts::ping_finish_us.
  int32_t silent_ping_us = 0;
  int32_t decide_wheels_us = 0;  ///< Last ping to a set_wheels (signed).
  int32_t decide_arm_us = 0;     ///< Last ping to a set_arm (signed).
  int32_t decide_state_us = 0;   ///< Last ping to a report_state (signed).
  uint32_t then_us = 0;          ///< Before the call after that one (after a wheels or arm).
  uint32_t pass_end_us = 0;      ///< From the pass's last call to the end of loop().
  /// When > 0: the decision and `then_us` are made only in a pass in which some reading
  /// was under this range, mm, and cost nothing otherwise (potential-field: its influence
  /// distance; with nobody inside it skips the field's sums and the inverse kinematics).
  uint32_t decide_within_mm = 0;
};

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_ALGORITHM_COSTS_H_
