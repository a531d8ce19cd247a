// Whether a scenario file fits a run directory: the commands that draw a run from its
// files (figures, compare, view, export) need the scenario's geometry, which a run
// directory does not hold, and check here, with one set of messages, that the file given
// is the one the run was made from.
#ifndef HRIBENCH_CORE_SCENARIO_FIT_H_
#define HRIBENCH_CORE_SCENARIO_FIT_H_

#include <cstddef>
#include <filesystem>
#include <string>

#include "hribench/core/run_dir_reader.h"
#include "hribench/core/scenario.h"

namespace hribench::core {

/// What a run directory says about the scenario it was run from.
struct RunScenario {
  std::filesystem::path dir;  ///< The run directory.
  std::string name;           ///< summary.json's "scenario"; "" when it names none.
  size_t people = 0;          ///< People in trace.csv.
};

/// Throws RunDirError unless `scenario` fits `run`:
/// - its name is the run's ("FILE: scenario 'A', but DIR/summary.json says the run is of
///   'B'", FILE being scenario.source); not checked when the run names no scenario or
///   `any_name` is true (compare --force-different);
/// - it has as many people as the trace ("DIR/trace.csv: N person(s), but scenario 'A'
///   has M"), always: the panels draw each person with the scenario's radius.
void check_scenario_fits_run(const Scenario& scenario, const RunScenario& run,
                             bool any_name = false);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_SCENARIO_FIT_H_
