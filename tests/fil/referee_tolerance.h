// How closely a native run and a firmware-in-the-loop run of one algorithm must agree: the
// one place the referee tests take their tolerances from (docs/fil.md, "Tolerance for
// continuous algorithms").
//
// The paper's two and nearest-first command only 0 and full drive: for them the native
// and FIL runs must give the very same commands in the same order. A continuous
// (variable-speed) algorithm, one that declares Algorithm::continuous_drive(), computes its drive
// from ranges, and the two sides' ranges differ by up to about a millimetre (the firmware times the
// echo in 4 us steps): a drive may then round one way natively and the other in FIL. For such an
// algorithm the commands are held to within kContinuousDriveStep per wheel, event by event, and the
// minimum clearance to within 1 cm. Their event counts may differ (a drive that rounds to
// a new value on one side only is an extra event there), so a continuous algorithm's
// commands are compared as functions of time: sampled every kDriveSampleUs, the two sides'
// drives differ by more than the step on at most kMaxOffStepShare of the samples (a change
// that one side makes one loop pass later than the other), and the arm poses commanded
// away from upright are the same set.
#ifndef HRIBENCH_TESTS_FIL_REFEREE_TOLERANCE_H_
#define HRIBENCH_TESTS_FIL_REFEREE_TOLERANCE_H_

#include <cstdint>
#include <string_view>

#include "hribench/controller/algorithms.h"

namespace hribench::fil {

/// Largest per-wheel difference of two matched drive commands of a continuous algorithm,
/// in drive units (of 100): a millimetre of range moves ssm's drive by a third of a unit
/// over its 300 mm band, and a millisecond of T_r by half a unit; 10 leaves room for both.
constexpr int kContinuousDriveStep = 10;

/// Sampling period of the drive comparison of a continuous algorithm, us.
constexpr int64_t kDriveSampleUs = 10000;

/// Largest share of drive samples whose difference exceeds the step.
constexpr double kMaxOffStepShare = 0.05;

/// What the referee allows between native and FIL for one algorithm.
struct RefereeTolerance {
  bool continuous = false;    ///< Variable-speed commands (drives other than 0, +-100).
  int drive_step = 0;         ///< Per-wheel difference of matched base commands; 0: equal.
  double clearance_m = 0.02;  ///< Minimum clearance.
};

/// The tolerance for `id`: exact for the threshold algorithms, continuous for those that
/// declare continuous drives (Algorithm::continuous_drive, read through the registry).
inline RefereeTolerance referee_tolerance(controller::AlgorithmId id) {
  if (controller::algorithm_continuous(id)) return {true, kContinuousDriveStep, 0.01};
  return {};
}

/// Why the referee cannot hold `id` on `scenario` (the file's stem, e.g. "two-people") yet,
/// or nullptr when it can; `noisy`: a run with sensor noise and dropout. Each entry is a
/// known disagreement (docs/fil.md), not a tolerance.
inline const char* known_disagreement([[maybe_unused]] controller::AlgorithmId id,
                                      [[maybe_unused]] bool noisy,
                                      [[maybe_unused]] std::string_view scenario) {
  // none left: nearest-first with noise (docs/fil.md, "Why nearest-first disagreed with
  // noise") was the native clock drifting behind the firmware's, 1.42 ms at 16.1 s of
  // paper-s1, by nearest-first's own per-pass residuals; its signed mega_costs()
  // (nearest_first.h) halve the drift there, and the run agrees
  return nullptr;
}

}  // namespace hribench::fil

#endif  // HRIBENCH_TESTS_FIL_REFEREE_TOLERANCE_H_
