// The statistics of a sweep against values worked out by hand.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "hribench/sweep/expansion.h"
#include "hribench/sweep/report_markdown.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/stats.h"
#include "hribench/sweep/sweep_stats.h"
#include "tiny_sweep.h"

namespace hribench::sweep {
namespace {

TEST(Wilson, MatchesHandComputedIntervals) {
  // z = 1.96: 5 of 10 -> centre 0.5, half-width 1.96/1.38415 * sqrt(0.025 + 0.0096) = 0.2634
  const RateEstimate half = wilson_interval(5, 10);
  EXPECT_DOUBLE_EQ(half.rate, 0.5);
  EXPECT_NEAR(half.lo, 0.2366, 1e-4);
  EXPECT_NEAR(half.hi, 0.7634, 1e-4);
  // 0 of 10: the interval is [0, 2 * (z^2/20) / (1 + z^2/10)] = [0, 0.2775], not empty
  const RateEstimate none = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.2775, 1e-4);
  // 10 of 10 mirrors it
  const RateEstimate all = wilson_interval(10, 10);
  EXPECT_NEAR(all.lo, 1.0 - 0.2775, 1e-4);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  // 2 of 4: centre 0.5, half-width (1.96/1.9604) * sqrt(0.0625 + 0.0600) = 0.3499
  const RateEstimate two = wilson_interval(2, 4);
  EXPECT_NEAR(two.lo, 0.1500, 1e-4);
  EXPECT_NEAR(two.hi, 0.8500, 1e-4);
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).rate));
}

TEST(Quantile, IsLinearBetweenOrderStatistics) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.25), 1.75);  // h = 3 * 0.25 = 0.75
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile_sorted(v, 1.0), 4.0);
}

TEST(Bootstrap, ConstantSampleHasZeroWidth) {
  const std::vector<double> v(7, 0.3);
  const MeanEstimate m = bootstrap_mean(v, 1);
  EXPECT_DOUBLE_EQ(m.mean, 0.3);
  EXPECT_DOUBLE_EQ(m.lo, 0.3);
  EXPECT_DOUBLE_EQ(m.hi, 0.3);
}

TEST(Bootstrap, TwoPointSampleSpansItsRange) {
  // resampled means of {0, 1} are 0, 0.5, 1 with chances 1/4, 1/2, 1/4: the 2.5% and
  // 97.5% quantiles of 1000 of them are 0 and 1
  const std::vector<double> v = {0.0, 1.0};
  const MeanEstimate m = bootstrap_mean(v, 42);
  EXPECT_DOUBLE_EQ(m.mean, 0.5);
  EXPECT_DOUBLE_EQ(m.lo, 0.0);
  EXPECT_DOUBLE_EQ(m.hi, 1.0);
}

TEST(Bootstrap, LargeSampleAgreesWithTheNormalInterval) {
  // 0..99: mean 49.5, sd 29.01, standard error 2.90: normal interval 49.5 +- 5.69
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back(i);
  const MeanEstimate m = bootstrap_mean(v, 9);
  EXPECT_DOUBLE_EQ(m.mean, 49.5);
  EXPECT_NEAR(m.lo, 49.5 - 5.69, 0.8);
  EXPECT_NEAR(m.hi, 49.5 + 5.69, 0.8);
  // same seed, same interval; another seed, a slightly different one
  EXPECT_EQ(bootstrap_mean(v, 9).lo, m.lo);
  EXPECT_NE(bootstrap_mean(v, 10).lo, m.lo);
}

TEST(SplitMix, BelowStaysBelowAndCoversTheRange) {
  SplitMix64 rng(3);
  std::vector<int> hits(7, 0);
  for (int i = 0; i < 7000; ++i) {
    const uint64_t x = rng.below(7);
    ASSERT_LT(x, 7u);
    ++hits[x];
  }
  for (int h : hits) EXPECT_NEAR(h, 1000, 150);  // about 5 standard deviations
}

// --- a tiny sweep: 1 point x 4 repetitions x 2 algorithms, with chosen metric values ---

using test_support::tiny_sweep;

/// Rows whose only non-zero metrics are contacts and min_clearance_m, and for the first
/// two runs of arm-first a reaction latency.
std::vector<ResultRow> tiny_rows(const Sweep& s) {
  const auto reps = expand_sweep(s);
  const std::vector<int> contacts[2] = {{1, 0, 0, 1}, {0, 0, 0, 0}};
  const std::vector<double> clearance[2] = {{0.1, 0.2, 0.3, 0.4}, {0.2, 0.3, 0.4, 0.5}};
  std::vector<ResultRow> rows;
  for (size_t rep = 0; rep < 4; ++rep) {
    for (size_t a = 0; a < 2; ++a) {
      core::RunOutput out;
      out.summary.contacts = contacts[a][rep];
      out.summary.min_clearance_m = clearance[a][rep];
      if (a == 0 && rep < 2) out.summary.reaction_latency_s = 0.25 * static_cast<double>(rep + 1);
      rows.push_back(make_result_row(s, rep * 2 + a, reps[rep], out));
    }
  }
  return rows;
}

const CellEstimate& cell(const SweepStats& st, size_t a, size_t p, const std::string& metric) {
  for (const auto& e : st.cells[a][p]) {
    if (e.metric == metric) return e;
  }
  throw std::runtime_error("no metric " + metric);
}

const PairedEstimate& pair(const SweepStats& st, size_t p, const std::string& metric) {
  for (const auto& e : st.paired[0].by_point[p]) {
    if (e.metric == metric) return e;
  }
  throw std::runtime_error("no metric " + metric);
}

TEST(SweepStats, RatesMeansAndPairedDifferencesOfATinySweep) {
  const Sweep s = tiny_sweep();
  const SweepStats st = compute_sweep_stats(s, tiny_rows(s));

  // arm-first: contacts in 2 of 4 runs -> Wilson [0.150, 0.850]
  const CellEstimate& rate_a = cell(st, 0, 0, "contact_rate");
  EXPECT_TRUE(rate_a.is_rate);
  EXPECT_EQ(rate_a.n, 4u);
  EXPECT_DOUBLE_EQ(rate_a.estimate, 0.5);
  EXPECT_NEAR(rate_a.lo, 0.1500, 1e-4);
  EXPECT_NEAR(rate_a.hi, 0.8500, 1e-4);
  // base-first: none of 4 -> [0, 2 (z^2/8) / (1 + z^2/4)] = [0, 0.4899]
  const CellEstimate& rate_b = cell(st, 1, 0, "contact_rate");
  EXPECT_DOUBLE_EQ(rate_b.estimate, 0.0);
  EXPECT_NEAR(rate_b.hi, 0.4899, 1e-4);

  // the mean clearance of arm-first is 0.25; its interval lies inside [0.1, 0.4]
  const CellEstimate& clr = cell(st, 0, 0, "min_clearance_m");
  EXPECT_DOUBLE_EQ(clr.estimate, 0.25);
  EXPECT_GE(clr.lo, 0.1);
  EXPECT_LE(clr.hi, 0.4);
  EXPECT_LT(clr.lo, clr.hi);

  // the latency is averaged over the two runs that have one: (0.25 + 0.5) / 2
  const CellEstimate& lat = cell(st, 0, 0, "reaction_latency_s");
  EXPECT_EQ(lat.n, 2u);
  EXPECT_DOUBLE_EQ(lat.estimate, 0.375);
  EXPECT_EQ(cell(st, 1, 0, "reaction_latency_s").n, 0u);

  // paired: base-first is 0.1 m clearer in every pair, so the interval is exactly 0.1
  const PairedEstimate& d_clr = pair(st, 0, "min_clearance_m");
  EXPECT_EQ(d_clr.pairs, 4u);
  EXPECT_NEAR(d_clr.mean_diff, 0.1, 1e-12);
  EXPECT_NEAR(d_clr.lo, 0.1, 1e-12);
  EXPECT_NEAR(d_clr.hi, 0.1, 1e-12);
  // contact rate difference -0.5, only arm-first had contacts (2 pairs), never base-first
  const PairedEstimate& d_rate = pair(st, 0, "contact_rate");
  EXPECT_DOUBLE_EQ(d_rate.mean_diff, -0.5);
  EXPECT_EQ(d_rate.only_algorithm, 0u);
  EXPECT_EQ(d_rate.only_reference, 2u);
  // the per-pair differences are {-1, 0, 0, -1}: the interval stays within [-1, 0]
  EXPECT_GE(d_rate.lo, -1.0);
  EXPECT_LE(d_rate.hi, 0.0);
  // a latency exists only for arm-first: no pairs
  EXPECT_EQ(pair(st, 0, "reaction_latency_s").pairs, 0u);
}

TEST(SweepStats, ABaselineTurnsTheComparisonAround) {
  Sweep s = tiny_sweep();
  const SweepStats first = compute_sweep_stats(s, tiny_rows(s));
  ASSERT_EQ(first.paired.size(), 1u);
  EXPECT_EQ(first.paired[0].algorithm, 1u);  // base-first - arm-first
  EXPECT_EQ(first.paired[0].reference, 0u);
  s.baseline = 1;  // baseline: base-first
  const SweepStats turned = compute_sweep_stats(s, tiny_rows(s));
  ASSERT_EQ(turned.paired.size(), 1u);
  EXPECT_EQ(turned.paired[0].algorithm, 0u);  // arm-first - base-first
  EXPECT_EQ(turned.paired[0].reference, 1u);
  const auto& d = turned.paired[0].by_point[0][turned.index("min_clearance_m")];
  EXPECT_NEAR(d.mean_diff, -0.1, 1e-12);  // arm-first is 0.1 m closer in every pair
  const auto& r = turned.paired[0].by_point[0][turned.index("contact_rate")];
  EXPECT_EQ(r.only_algorithm, 2u);  // only arm-first had contacts, in 2 pairs
  EXPECT_EQ(r.only_reference, 0u);
}

TEST(SweepStats, WithoutABaselineEveryPairIsCompared) {
  Sweep s = tiny_sweep();
  s.study.algorithms.push_back(s.study.algorithms[0]);  // a third column (the same algorithm again)
  EXPECT_EQ(s.comparisons(), (std::vector<std::pair<size_t, size_t>>{{1, 0}, {2, 0}, {2, 1}}));
  s.baseline = 2;
  EXPECT_EQ(s.comparisons(), (std::vector<std::pair<size_t, size_t>>{{0, 2}, {1, 2}}));
}

TEST(PairedText, TinyDifferencesGetTheirDigitsAndNoneReadsNoDifference) {
  PairedEstimate e;
  e.pairs = 5;
  EXPECT_EQ(paired_text(e, false), "no difference");
  EXPECT_EQ(paired_text(e, true), "no difference");
  e.mean_diff = 1.3e-8;  // arithmetic noise of nanometres
  e.lo = 3e-9;
  e.hi = 2.5e-8;
  EXPECT_EQ(paired_text(e, false), "no difference");
  e.mean_diff = -0.00042;
  e.lo = -0.00051;
  e.hi = -0.00033;
  EXPECT_EQ(paired_text(e, false), "**-0.00042 [-0.00051, -0.00033]**");
  e.mean_diff = 0.012;
  e.lo = -1e-9;  // prints as zero: no "-0.000"
  e.hi = 0.02;
  EXPECT_EQ(paired_text(e, false), "+0.012 [0.000, 0.020]");
  e.mean_diff = 0.25;
  e.lo = 0.1;
  e.hi = 0.4;
  e.only_algorithm = 3;
  e.only_reference = 1;
  EXPECT_EQ(paired_text(e, true), "**+0.25 [0.10, 0.40] (3:1)**");
  e.pairs = 0;
  EXPECT_EQ(paired_text(e, false), "n/a");
}

TEST(SweepStats, RowOrderDoesNotChangeTheEstimates) {
  const Sweep s = tiny_sweep();
  std::vector<ResultRow> rows = tiny_rows(s);
  const SweepStats a = compute_sweep_stats(s, rows);
  std::reverse(rows.begin(), rows.end());
  const SweepStats b = compute_sweep_stats(s, rows);
  const CellEstimate& x = cell(a, 0, 0, "min_clearance_m");
  const CellEstimate& y = cell(b, 0, 0, "min_clearance_m");
  EXPECT_EQ(x.lo, y.lo);
  EXPECT_EQ(x.hi, y.hi);
}

}  // namespace
}  // namespace hribench::sweep
