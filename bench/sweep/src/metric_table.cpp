// The rows of a sweep as numbers.
#include "metric_table.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "hribench/sweep/stats.h"

namespace hribench::sweep {

size_t MetricTable::index(const std::string& name) const {
  return static_cast<size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

MetricTable make_metric_table(const Sweep& sweep, const std::vector<ResultRow>& rows) {
  MetricTable t;
  const auto& metrics = result_metric_names();
  for (const auto& r : report_rates()) t.names.push_back(r.name);
  t.num_rates = t.names.size();
  for (const auto& m : metrics) t.names.push_back(m);
  std::vector<size_t> rate_source;
  for (const auto& r : report_rates()) {
    rate_source.push_back(
        static_cast<size_t>(std::find(metrics.begin(), metrics.end(), r.metric) - metrics.begin()));
  }
  const size_t algs = sweep.study.algorithms.size();
  const size_t reps = static_cast<size_t>(sweep.runs_per_point);
  for (const auto& row : rows) {
    MetricTable::Row out;
    out.replicate = row.run_id / algs;
    out.algorithm = row.run_id % algs;
    out.point = out.replicate / reps;
    std::vector<std::optional<double>> m(metrics.size());
    for (size_t i = 0; i < metrics.size(); ++i) m[i] = result_metric_value(row, i);
    for (size_t i = 0; i < rate_source.size(); ++i) {
      const auto& v = m[rate_source[i]];
      out.values.push_back(v ? std::optional<double>(*v > 0.0 ? 1.0 : 0.0) : std::nullopt);
    }
    for (auto& v : m) out.values.push_back(v);
    out.varied = row.varied;
    t.rows.push_back(std::move(out));
  }
  // run_id order: the bootstrap resamples by position, so the order must not depend on
  // which thread or shard finished first
  std::sort(t.rows.begin(), t.rows.end(),
            [algs](const MetricTable::Row& a, const MetricTable::Row& b) {
              return a.replicate * algs + a.algorithm < b.replicate * algs + b.algorithm;
            });
  return t;
}

CellEstimate estimate_cell(const std::string& name, bool is_rate, const std::vector<double>& v,
                           uint64_t seed) {
  CellEstimate e;
  e.metric = name;
  e.is_rate = is_rate;
  e.n = v.size();
  if (is_rate) {
    size_t k = 0;
    for (double x : v) k += x > 0.5 ? 1 : 0;
    const RateEstimate r = wilson_interval(k, v.size());
    e.estimate = r.rate;
    e.lo = r.lo;
    e.hi = r.hi;
  } else {
    const MeanEstimate m = bootstrap_mean(v, seed);
    e.estimate = m.mean;
    e.lo = m.lo;
    e.hi = m.hi;
  }
  return e;
}

std::string shortest_cell(double v) {
  return std::isnan(v) ? "" : fmt::format("{}", v);
}

}  // namespace hribench::sweep
