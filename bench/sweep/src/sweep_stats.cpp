// The statistics of a sweep's rows: cells and paired differences.
#include "hribench/sweep/sweep_stats.h"

#include <algorithm>

#include "hribench/sweep/stats.h"
#include "metric_table.h"

namespace hribench::sweep {
namespace {

/// Salts of the bootstrap streams of cells and paired differences, so neither shares a
/// stream with the other, with the figures' or with the run seeds.
constexpr uint64_t kCellSalt = 0xce11'5eed'0000'0001ULL;
constexpr uint64_t kPairSalt = 0x9a12'5eed'0000'0002ULL;

}  // namespace

size_t SweepStats::index(const std::string& name) const {
  return static_cast<size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

const std::vector<RateDef>& report_rates() {
  static const std::vector<RateDef> rates = {
      {"contact_rate", "contacts", "contact rate"},
      {"unanswered_rate", "unanswered_intrusions", "unanswered rate"},
      {"obstacle_contact_rate", "obstacle_contacts", "obstacle contact rate"},
  };
  return rates;
}

SweepStats compute_sweep_stats(const Sweep& sweep, const std::vector<ResultRow>& rows) {
  const MetricTable t = make_metric_table(sweep, rows);
  const size_t algs = sweep.study.algorithms.size();
  const size_t points = sweep.num_points();
  const size_t metrics = t.names.size();
  SweepStats s;
  s.names = t.names;
  s.num_rates = t.num_rates;

  // cells: values[a][p][m], p == points pooled
  std::vector<std::vector<std::vector<std::vector<double>>>> values(
      algs, std::vector<std::vector<std::vector<double>>>(
                points + 1, std::vector<std::vector<double>>(metrics)));
  for (const auto& row : t.rows) {
    for (size_t m = 0; m < metrics; ++m) {
      if (!row.values[m]) continue;
      values[row.algorithm][row.point][m].push_back(*row.values[m]);
      if (points > 1) values[row.algorithm][points][m].push_back(*row.values[m]);
    }
  }
  s.cells.assign(algs, std::vector<std::vector<CellEstimate>>(points + 1));
  for (size_t a = 0; a < algs; ++a) {
    for (size_t p = 0; p <= points; ++p) {
      if (p == points && points == 1) {
        s.cells[a][p] = s.cells[a][0];  // one point: pooled is that point
        continue;
      }
      for (size_t m = 0; m < metrics; ++m) {
        const uint64_t seed =
            derive_seed(derive_seed(sweep.study.seed ^ kCellSalt, a * (points + 1) + p), m);
        s.cells[a][p].push_back(estimate_cell(t.names[m], m < t.num_rates, values[a][p][m], seed));
      }
    }
  }

  // paired differences of each comparison, by replicate
  const size_t reps = sweep.num_replicates();
  std::vector<std::vector<const MetricTable::Row*>> by_rep(
      reps, std::vector<const MetricTable::Row*>(algs));
  for (const auto& row : t.rows) by_rep[row.replicate][row.algorithm] = &row;
  for (const auto& [b, ref_alg] : sweep.comparisons()) {
    PairedComparison& pc = s.paired.emplace_back();
    pc.algorithm = b;
    pc.reference = ref_alg;
    pc.by_point.resize(points + 1);
    std::vector<std::vector<std::vector<double>>> diffs(points + 1,
                                                        std::vector<std::vector<double>>(metrics));
    std::vector<std::vector<size_t>> only_b(points + 1, std::vector<size_t>(metrics, 0));
    std::vector<std::vector<size_t>> only_ref(points + 1, std::vector<size_t>(metrics, 0));
    for (size_t r = 0; r < reps; ++r) {
      const MetricTable::Row* ref = by_rep[r][ref_alg];
      const MetricTable::Row* alt = by_rep[r][b];
      if (!ref || !alt) continue;
      for (size_t m = 0; m < metrics; ++m) {
        if (!ref->values[m] || !alt->values[m]) continue;
        const double d = *alt->values[m] - *ref->values[m];
        for (size_t p : {ref->point, points}) {
          if (p == points && points == 1) continue;
          diffs[p][m].push_back(d);
          if (m < t.num_rates) {
            only_b[p][m] += d > 0.5 ? 1 : 0;
            only_ref[p][m] += d < -0.5 ? 1 : 0;
          }
        }
      }
    }
    for (size_t p = 0; p <= points; ++p) {
      if (p == points && points == 1) {
        pc.by_point[p] = pc.by_point[0];
        continue;
      }
      for (size_t m = 0; m < metrics; ++m) {
        PairedEstimate e;
        e.metric = t.names[m];
        // against algorithm 0 the stream of earlier versions (which compared only with it)
        const size_t stream = (ref_alg * algs + b) * (points + 1) + p;
        const MeanEstimate me = bootstrap_mean(
            diffs[p][m], derive_seed(derive_seed(sweep.study.seed ^ kPairSalt, stream), m));
        e.pairs = me.n;
        e.mean_diff = me.mean;
        e.lo = me.lo;
        e.hi = me.hi;
        e.only_algorithm = only_b[p][m];
        e.only_reference = only_ref[p][m];
        pc.by_point[p].push_back(e);
      }
    }
  }
  return s;
}

}  // namespace hribench::sweep
