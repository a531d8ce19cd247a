// The rows of a sweep as numbers, for the statistics and the figures (private to the
// sweep library).
#ifndef HRIBENCH_SWEEP_METRIC_TABLE_H_
#define HRIBENCH_SWEEP_METRIC_TABLE_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hribench/sweep/results.h"
#include "hribench/sweep/spec.h"
#include "hribench/sweep/sweep_stats.h"

namespace hribench::sweep {

/// The rows as numbers: rows[i].values[m] for column m (the rates first, then every
/// metric of result_metric_names()).
struct MetricTable {
  std::vector<std::string> names;  ///< Rate names, then metric names.
  size_t num_rates = 0;            ///< The first num_rates columns are rates (0 or 1).
  struct Row {
    size_t replicate = 0, point = 0, algorithm = 0;  ///< Indices into the sweep.
    std::vector<std::optional<double>> values;       ///< nullopt: no value (a null metric).
    std::vector<std::string> varied;                 ///< The varied cells, as written.
  };
  std::vector<Row> rows;  ///< In run_id order.

  /// The column of a rate or metric name (names.size() when there is none).
  size_t index(const std::string& name) const;
};

/// The table of `rows` (any order).
MetricTable make_metric_table(const Sweep& sweep, const std::vector<ResultRow>& rows);

/// The estimate of one cell: a Wilson interval of a rate (values 0 or 1) or a bootstrap
/// interval of a mean, the bootstrap drawn from `seed`.
CellEstimate estimate_cell(const std::string& name, bool is_rate, const std::vector<double>& v,
                           uint64_t seed);

/// A number in shortest round-trip form; NaN as an empty cell (stats.csv, paired.csv and
/// the figures' data).
std::string shortest_cell(double v);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_METRIC_TABLE_H_
