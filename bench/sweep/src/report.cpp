// A sweep's report: stats.csv, paired.csv, the figures and report.md.
#include "hribench/sweep/report.h"

#include <fmt/format.h>

#include "hribench/io/files.h"
#include "hribench/sweep/report_markdown.h"
#include "metric_table.h"
#include "report_figures.h"

namespace hribench::sweep {
namespace {

std::string alg_name(const Sweep& sweep, size_t a) {
  return controller::algorithm_name(sweep.study.algorithms[a]);
}

/// A point's name in the CSV files; the pooled index (num_points()) is "all".
std::string point_name(const Sweep& sweep, size_t p) {
  return p == sweep.num_points() ? std::string("all") : fmt::format("{}", p);
}

/// stats.csv: every estimate of every cell, one per line.
std::string stats_csv_text(const Sweep& sweep, const SweepStats& s) {
  const size_t points = sweep.num_points();
  std::string stats = "algorithm,point_id,metric,kind,n,estimate,lo,hi\n";
  for (size_t a = 0; a < sweep.study.algorithms.size(); ++a) {
    for (size_t p = 0; p <= points; ++p) {
      if (p == points && points == 1) continue;  // one point: pooled is that point
      for (const auto& e : s.cells[a][p]) {
        stats += fmt::format("{},{},{},{},{},{},{},{}\n", alg_name(sweep, a), point_name(sweep, p),
                             e.metric, e.is_rate ? "rate_wilson" : "mean_bootstrap", e.n,
                             shortest_cell(e.estimate), shortest_cell(e.lo), shortest_cell(e.hi));
      }
    }
  }
  return stats;
}

/// paired.csv: every paired difference of every comparison, one per line.
std::string paired_csv_text(const Sweep& sweep, const SweepStats& s) {
  const size_t points = sweep.num_points();
  std::string paired =
      "algorithm,reference,point_id,metric,pairs,mean_diff,lo,hi,only_algorithm,only_reference\n";
  for (const PairedComparison& pc : s.paired) {
    for (size_t p = 0; p <= points; ++p) {
      if (p == points && points == 1) continue;
      for (const auto& e : pc.by_point[p]) {
        paired += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", alg_name(sweep, pc.algorithm),
                              alg_name(sweep, pc.reference), point_name(sweep, p), e.metric,
                              e.pairs, shortest_cell(e.mean_diff), shortest_cell(e.lo),
                              shortest_cell(e.hi), e.only_algorithm, e.only_reference);
      }
    }
  }
  return paired;
}

}  // namespace

void write_sweep_report(const std::filesystem::path& dir, const Sweep& sweep,
                        const std::vector<ResultRow>& rows, const Shard& shard) {
  const SweepStats s = compute_sweep_stats(sweep, rows);
  io::write_file_atomic(dir / "stats.csv", stats_csv_text(sweep, s), io::Durability::kSynced);
  io::write_file_atomic(dir / "paired.csv", paired_csv_text(sweep, s), io::Durability::kSynced);
  const std::vector<ReportFigure> figures =
      draw_sweep_figures(dir, sweep, make_metric_table(sweep, rows));
  io::write_file_atomic(dir / "report.md", report_markdown(sweep, s, rows.size(), shard, figures),
                        io::Durability::kSynced);
}

}  // namespace hribench::sweep
