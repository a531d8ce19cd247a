// The worst run of each algorithm and grid point, and the report section linking them.
#include "hribench/sweep/worst_runs.h"

#include <optional>

#include <fmt/format.h>

#include "hribench/io/files.h"
#include "hribench/sweep/expansion.h"

namespace hribench::sweep {

std::vector<WorstRun> select_worst_runs(const Sweep& sweep, const std::vector<ResultRow>& rows) {
  const size_t algs = sweep.study.algorithms.size();
  const size_t points = sweep.num_points();
  // cells[a * points + p]: the worst row so far of algorithm a at point p
  std::vector<std::optional<WorstRun>> cells(algs * points);
  for (const auto& row : rows) {
    const size_t a = run_algorithm(sweep, row.run_id);
    std::optional<WorstRun>& cell = cells[a * points + row.point_id];
    const double c = row.summary.min_clearance_m;
    const bool worse =
        !cell || c < cell->min_clearance_m ||
        (c == cell->min_clearance_m && row.run_id < cell->run_id);  // ties: lowest run_id
    if (worse) cell = WorstRun{a, row.point_id, row.run_id, row.seed, c};
  }
  std::vector<WorstRun> worst;
  for (const auto& cell : cells) {
    if (cell) worst.push_back(*cell);
  }
  return worst;
}

std::filesystem::path worst_run_dir(const Sweep& sweep, const WorstRun& worst) {
  return std::filesystem::path("worst") /
         fmt::format("{}-p{}", controller::algorithm_name(sweep.study.algorithms[worst.algorithm]),
                     worst.point_id);
}

std::string worst_runs_section(const Sweep& sweep, const std::vector<WorstRun>& worst) {
  if (worst.empty()) return "";
  std::string md =
      "## Worst runs\n\nThe run with the lowest minimum clearance of each algorithm and grid "
      "point (ties: the lowest run_id), run again with a trace into worst/; open its replay "
      "in a browser.\n\n"
      "| algorithm | point | min clearance (m) | run_id | seed | replay |\n"
      "|---|---|---|---|---|---|\n";
  for (const auto& w : worst) {
    const std::string dir = worst_run_dir(sweep, w).generic_string();
    md += fmt::format("| {} | {} | {:.3f} | {} | {} | [{}]({}/replay.html) |\n",
                      controller::algorithm_name(sweep.study.algorithms[w.algorithm]), w.point_id,
                      w.min_clearance_m, w.run_id, w.seed, dir, dir);
  }
  md += "\n";
  return md;
}

void append_worst_runs_section(const std::filesystem::path& dir, const Sweep& sweep,
                               const std::vector<WorstRun>& worst) {
  const std::filesystem::path report = dir / "report.md";
  std::string md = io::read_file(report).value_or("");
  if (!md.empty() && !md.ends_with("\n\n")) md += "\n";  // a blank line before the heading
  md += worst_runs_section(sweep, worst);
  io::write_file_atomic(report, md, io::Durability::kSynced);
}

}  // namespace hribench::sweep
