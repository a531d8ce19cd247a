// The worst runs of a sweep, re-run with a trace and drawn as replay pages.
#include "worst_replays.h"

#include "hribench/core/run_dir.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/runner.h"
#include "hribench/sweep/worst_runs.h"
#include "hribench/view/replay.h"

namespace hribench::cli {

size_t write_worst_replays(const std::filesystem::path& dir, const sweep::Sweep& sweep,
                           const std::vector<sweep::Replicate>& replicates) {
  const sweep::ResultsFile results =
      sweep::read_results_file(dir / "results.csv", sweep, /*allow_torn_tail=*/false);
  const std::vector<sweep::WorstRun> worst = sweep::select_worst_runs(sweep, results.rows);
  for (const auto& w : worst) {
    // a run is a pure function of its replicate's scenario, algorithm and seed: the re-run
    // has the row's metrics, now with the trace the replay needs
    const core::RunOutput run = sweep::run_one(sweep, replicates, w.run_id, /*trace=*/true);
    const std::filesystem::path run_dir = dir / sweep::worst_run_dir(sweep, w);
    core::write_run_dir(run_dir, run);
    core::Scenario scenario = replicates[sweep::run_replicate(sweep, w.run_id)].scenario;
    scenario.robot.algorithm = sweep.study.algorithms[w.algorithm];
    view::write_run_replay(run_dir, scenario);
  }
  sweep::append_worst_runs_section(dir, sweep, worst);
  return worst.size();
}

}  // namespace hribench::cli
