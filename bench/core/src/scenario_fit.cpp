#include "hribench/core/scenario_fit.h"

#include <fmt/format.h>

namespace hribench::core {

void check_scenario_fits_run(const Scenario& scenario, const RunScenario& run, bool any_name) {
  if (!any_name && !run.name.empty() && run.name != scenario.name) {
    throw RunDirError(scenario.source, 0, 0,
                      fmt::format("scenario '{}', but {} says the run is of '{}'", scenario.name,
                                  (run.dir / "summary.json").string(), run.name));
  }
  if (run.people != scenario.humans.size()) {
    throw RunDirError((run.dir / "trace.csv").string(), 0, 0,
                      fmt::format("{} person(s), but scenario '{}' has {}", run.people,
                                  scenario.name, scenario.humans.size()));
  }
}

}  // namespace hribench::core
