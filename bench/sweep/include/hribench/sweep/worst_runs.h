// The worst run of each algorithm and grid point (lowest minimum clearance), for
// `hribench sweep --replays`: which runs they are, the folder each is written to and the
// "Worst runs" section of report.md that links their replays. Re-running and drawing the
// replays is the command's (cli/), which may use bench/view; this library may not.
#ifndef HRIBENCH_SWEEP_WORST_RUNS_H_
#define HRIBENCH_SWEEP_WORST_RUNS_H_

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hribench/sweep/results.h"
#include "hribench/sweep/spec.h"

namespace hribench::sweep {

/// The worst run of one (algorithm, grid point) cell.
struct WorstRun {
  size_t algorithm = 0;          ///< Index into sweep.study.algorithms.
  size_t point_id = 0;           ///< Grid point.
  size_t run_id = 0;             ///< The run.
  uint64_t seed = 0;             ///< Its replicate's seed.
  double min_clearance_m = 0.0;  ///< Its minimum clearance, m (results.csv's value).
};

/// For every (algorithm, grid point) cell that has rows, the row with the lowest
/// min_clearance_m (ties: the lowest run_id). `rows` may be in any order and cover only
/// part of the sweep (a shard); cells without rows are left out. Ordered by algorithm (the
/// sweep's order), then grid point.
std::vector<WorstRun> select_worst_runs(const Sweep& sweep, const std::vector<ResultRow>& rows);

/// The folder of `worst` relative to the sweep's directory: "worst/ALGORITHM-pPOINT",
/// e.g. "worst/arm-first-p2".
std::filesystem::path worst_run_dir(const Sweep& sweep, const WorstRun& worst);

/// "Worst runs": one line per cell linking WORST_DIR/replay.html (a relative link) with the
/// run's minimum clearance, run_id and seed. Empty for no runs.
std::string worst_runs_section(const Sweep& sweep, const std::vector<WorstRun>& worst);

/// Appends worst_runs_section(sweep, worst) to DIR/report.md (rewritten atomically).
void append_worst_runs_section(const std::filesystem::path& dir, const Sweep& sweep,
                               const std::vector<WorstRun>& worst);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_WORST_RUNS_H_
