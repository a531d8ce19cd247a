// The statistics of a sweep and its report: report.md, stats.csv, paired.csv and figures.
//
// Every interval is 95%. Rates (the share of runs with a contact, with an unanswered
// intrusion, with an obstacle contact) get Wilson score intervals; means get percentile
// bootstrap intervals (kBootstrapResamples resamples from a stream seeded by the sweep
// seed and the cell, so the same rows always give the same report). A paired difference
// compares two algorithms on the same replicates (same grid point, drawn values and seed):
// the mean of the per-replicate differences, with a bootstrap interval.
#ifndef HRIBENCH_SWEEP_REPORT_H_
#define HRIBENCH_SWEEP_REPORT_H_

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hribench/sweep/expansion.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/stats.h"

namespace hribench::sweep {

/// A rate defined on each run: whether `metric` (an integer count) is above zero.
struct RateDef {
  std::string name;    ///< e.g. "contact_rate".
  std::string metric;  ///< The results.csv count column it is taken from, e.g. "contacts".
  std::string label;   ///< For humans, e.g. "contact rate".
};

/// The rates a report shows: contact_rate (contacts > 0), unanswered_rate
/// (unanswered_intrusions > 0), obstacle_contact_rate (obstacle_contacts > 0).
const std::vector<RateDef>& report_rates();

/// One estimate of one cell (algorithm x grid point, or pooled over points).
struct CellEstimate {
  std::string metric;     ///< Metric or rate name.
  bool is_rate = false;   ///< Wilson (true) or bootstrap mean (false).
  size_t n = 0;           ///< Runs with a value (optional metrics can be empty).
  double estimate = 0.0;  ///< Rate or mean; NaN when n == 0.
  double lo = 0.0;        ///< 95% interval, lower end.
  double hi = 0.0;        ///< 95% interval, upper end.
};

/// A paired difference `algorithm - reference` of one metric or rate on one cell.
struct PairedEstimate {
  std::string metric;         ///< Metric or rate name.
  size_t pairs = 0;           ///< Replicates with a value for both algorithms.
  double mean_diff = 0.0;     ///< Mean of (algorithm - reference) over the pairs; NaN at 0.
  double lo = 0.0;            ///< Bootstrap 95% interval, lower end.
  double hi = 0.0;            ///< Bootstrap 95% interval, upper end.
  size_t only_algorithm = 0;  ///< Rates: pairs where only the algorithm had the event.
  size_t only_reference = 0;  ///< Rates: pairs where only the reference had it.
};

/// The numbers behind a report.
struct SweepStats {
  /// cells[a][p]: algorithm a at grid point p; cells[a][P] pooled over every point.
  /// Each holds the rates first (report_rates() order), then every metric.
  std::vector<std::vector<std::vector<CellEstimate>>> cells;
  /// paired[b-1][p]: algorithm b against algorithm 0, per point and pooled (index P).
  std::vector<std::vector<std::vector<PairedEstimate>>> paired;
};

/// Computes every estimate from the rows (any order; a shard's rows give that shard's).
SweepStats compute_sweep_stats(const Sweep& sweep, const std::vector<ResultRow>& rows);

/// Writes DIR/report.md, DIR/stats.csv, DIR/paired.csv and DIR/figures/ (gnuplot scripts,
/// their data, PNG and SVG). The text files depend only on the sweep and the rows.
void write_sweep_report(const std::filesystem::path& dir, const Sweep& sweep,
                        const std::vector<ResultRow>& rows, const Shard& shard);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_REPORT_H_
