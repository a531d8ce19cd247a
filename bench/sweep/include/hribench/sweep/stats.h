// Statistics for sweeps: seeded random streams, bootstrap intervals for means and Wilson
// intervals for rates. Everything here is deterministic: the same data and seed give the
// same interval, on any machine and with any number of threads.
#ifndef HRIBENCH_SWEEP_STATS_H_
#define HRIBENCH_SWEEP_STATS_H_

#include <cstddef>
#include <cstdint>
#include <span>

namespace hribench::sweep {

/// The splitmix64 finaliser (Steele, Lea and Flood 2014): a bijection on 64-bit words whose
/// output bits each depend on every input bit. Used to derive independent seeds.
uint64_t mix64(uint64_t x);

/// A seed for stream `index` of the family `seed`: mix64 applied to both, so neighbouring
/// indices (run 7 and run 8) give unrelated seeds.
uint64_t derive_seed(uint64_t seed, uint64_t index);

/// splitmix64 generator: tiny state, passes BigCrush, and any 64-bit seed is a good seed.
class SplitMix64 {
 public:
  /// A stream that starts from `seed`.
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  /// Next 64 random bits.
  uint64_t next();
  /// Uniform double in [0, 1) with 53 random bits.
  double uniform01();
  /// Uniform integer in [0, n), n >= 1 (multiply-shift of the top 32 bits; bias below
  /// n / 2^32, negligible for the sample sizes of a sweep).
  uint64_t below(uint64_t n);

 private:
  uint64_t state_;
};

/// z for a two-sided 95% interval: the 0.975 quantile of the standard normal.
constexpr double kZ95 = 1.959963984540054;

/// Bootstrap resamples used for every mean interval of a sweep report.
constexpr int kBootstrapResamples = 1000;

/// A mean and its confidence interval. With n == 0 all three are NaN.
struct MeanEstimate {
  size_t n = 0;       ///< Values the mean is over.
  double mean = 0.0;  ///< Sample mean.
  double lo = 0.0;    ///< Lower end of the interval.
  double hi = 0.0;    ///< Upper end of the interval.
};

/// A rate (k of n) and its confidence interval. With n == 0 all three are NaN.
struct RateEstimate {
  size_t n = 0;       ///< Trials.
  size_t k = 0;       ///< Successes.
  double rate = 0.0;  ///< k / n.
  double lo = 0.0;    ///< Lower end of the Wilson interval.
  double hi = 0.0;    ///< Upper end of the Wilson interval.
};

/// Wilson score interval for k successes in n trials (Wilson 1927): centre
/// (p + z^2/2n) / (1 + z^2/n), half-width z / (1 + z^2/n) * sqrt(p(1-p)/n + z^2/4n^2).
/// Unlike the normal approximation it stays inside [0, 1] and is not empty at k = 0 or n.
RateEstimate wilson_interval(size_t k, size_t n, double z = kZ95);

/// Percentile bootstrap interval for the mean of `values` (Efron 1979): `resamples`
/// resamples with replacement drawn from SplitMix64(seed), interval = the (1-c)/2 and
/// (1+c)/2 quantiles (linear interpolation, R's type 7) of the resampled means. One value
/// gives a zero-width interval at that value.
MeanEstimate bootstrap_mean(std::span<const double> values, uint64_t seed,
                            int resamples = kBootstrapResamples, double confidence = 0.95);

/// Quantile q in [0, 1] of ascending `sorted` values by linear interpolation between order
/// statistics (R's type 7, numpy's default). NaN when empty.
double quantile_sorted(std::span<const double> sorted, double q);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_STATS_H_
