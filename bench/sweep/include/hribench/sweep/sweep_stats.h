// The statistics of a sweep's rows: an estimate per cell (algorithm x grid point, and
// pooled) and the paired differences between algorithms. stats.h has the intervals.
//
// Every interval is 95%. Rates (the share of runs with a contact, with an unanswered
// intrusion, with an obstacle contact) get Wilson score intervals; means get percentile
// bootstrap intervals (kBootstrapResamples resamples from a stream seeded by the sweep
// seed and the cell, so the same rows always give the same numbers). A paired difference
// compares two algorithms on the same replicates (same grid point, drawn values and seed):
// the mean of the per-replicate differences, with a bootstrap interval.
#ifndef HRIBENCH_SWEEP_SWEEP_STATS_H_
#define HRIBENCH_SWEEP_SWEEP_STATS_H_

#include <cstddef>
#include <string>
#include <vector>

#include "hribench/sweep/results.h"
#include "hribench/sweep/spec.h"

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

/// The paired differences of one comparison: `algorithm - reference`.
struct PairedComparison {
  size_t algorithm = 0;  ///< Index into Sweep::study.algorithms.
  size_t reference = 0;  ///< Index into Sweep::study.algorithms.
  /// by_point[p]: every rate and metric (SweepStats::names order) at grid point p, and
  /// pooled over every point at index P.
  std::vector<std::vector<PairedEstimate>> by_point;
};

/// The numbers behind a report.
struct SweepStats {
  /// The estimated quantities: the rates (report_rates() order), then every metric of
  /// result_metric_names(). Each cell and pair list below is in this order.
  std::vector<std::string> names;
  size_t num_rates = 0;  ///< The first num_rates names are rates.
  /// cells[a][p]: algorithm a at grid point p; cells[a][P] pooled over every point.
  std::vector<std::vector<std::vector<CellEstimate>>> cells;
  /// One entry per Sweep::comparisons() pair, in that order.
  std::vector<PairedComparison> paired;

  /// The position of a rate or metric in `names` (names.size() when there is none).
  size_t index(const std::string& name) const;
};

/// Computes every estimate from the rows (any order; a shard's rows give that shard's).
SweepStats compute_sweep_stats(const Sweep& sweep, const std::vector<ResultRow>& rows);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_SWEEP_STATS_H_
