// A sweep small enough to reason about by hand, shared by the statistics and report tests:
// one grid point, four repetitions, two algorithms (eight runs of a 1 s scenario).
#ifndef HRIBENCH_TESTS_SWEEP_TINY_SWEEP_H_
#define HRIBENCH_TESTS_SWEEP_TINY_SWEEP_H_

#include <yaml-cpp/yaml.h>

#include "hribench/sweep/spec.h"

namespace hribench::sweep::test_support {

/// 1 point x 4 repetitions x 2 algorithms (arm-first, base-first).
inline Sweep tiny_sweep() {
  return parse_sweep(YAML::Load("name: tiny\n"
                                "algorithms: [arm-first, base-first]\n"
                                "runs_per_point: 4\n"
                                "scenario:\n"
                                "  name: tiny\n"
                                "  duration_s: 1\n"
                                "  robot: {start: [0, 0], algorithm: arm-first}\n"
                                "  humans: [{start: [2, 0]}]\n"),
                     "tiny.yaml", ".");
}

}  // namespace hribench::sweep::test_support

#endif  // HRIBENCH_TESTS_SWEEP_TINY_SWEEP_H_
