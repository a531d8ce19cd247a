// Running a scenario natively: its algorithm on the native board, for its duration.
#ifndef HRIBENCH_CORE_RUNNER_H_
#define HRIBENCH_CORE_RUNNER_H_

#include "hribench/core/scenario.h"
#include "hribench/core/world_driver.h"

namespace hribench::core {

/// Runs a scenario natively: its algorithm, on the simulated board, for its duration.
RunOutput run_native(const Scenario& scenario, bool trace = true);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_RUNNER_H_
