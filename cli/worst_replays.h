// `sweep --replays` and `merge --replays`: the worst run of each algorithm and grid point
// run again with a trace, its run directory and replay page under DIR/worst/, and the
// "Worst runs" section of DIR/report.md. It lives in cli/ because it joins bench/sweep
// (which runs) and bench/view (which draws), and neither may depend on the other.
#ifndef HRIBENCH_CLI_WORST_REPLAYS_H_
#define HRIBENCH_CLI_WORST_REPLAYS_H_

#include <cstddef>
#include <filesystem>
#include <vector>

#include "hribench/sweep/expansion.h"
#include "hribench/sweep/spec.h"

namespace hribench::cli {

/// Reads DIR/results.csv of `sweep` (expanded to `replicates`), picks the worst run of each
/// algorithm and grid point (sweep::select_worst_runs), runs each again with a trace into
/// DIR/worst/ALGORITHM-pPOINT/ (trace.csv, summary.json, events.csv, replay.html) and
/// appends the section linking them to DIR/report.md, which must exist. Returns how many
/// replays it wrote.
size_t write_worst_replays(const std::filesystem::path& dir, const sweep::Sweep& sweep,
                           const std::vector<sweep::Replicate>& replicates);

}  // namespace hribench::cli

#endif  // HRIBENCH_CLI_WORST_REPLAYS_H_
