#include "hribench/sweep/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hribench::sweep {

uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

uint64_t derive_seed(uint64_t seed, uint64_t index) {
  // the golden-ratio increment keeps (seed, 0) away from the fixed point mix64(0) = 0
  return mix64(mix64(seed + 0x9e3779b97f4a7c15ULL) ^ (index + 0x632be59bd9b4e019ULL));
}

uint64_t SplitMix64::next() {
  state_ += 0x9e3779b97f4a7c15ULL;
  return mix64(state_);
}

double SplitMix64::uniform01() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

uint64_t SplitMix64::below(uint64_t n) {
  // multiply-shift on the top 32 bits: no division and no 128-bit type (ISO C++ has none);
  // the bias is below n / 2^32, under 1e-5 for any sample a sweep resamples
  if (n <= UINT32_MAX) return ((next() >> 32) * n) >> 32;
  return next() % n;
}

RateEstimate wilson_interval(size_t k, size_t n, double z) {
  RateEstimate r;
  r.n = n;
  r.k = k;
  if (n == 0) {
    r.rate = r.lo = r.hi = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const double nd = static_cast<double>(n);
  const double p = static_cast<double>(k) / nd;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / nd;
  const double centre = (p + z2 / (2.0 * nd)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / nd + z2 / (4.0 * nd * nd));
  r.rate = p;
  r.lo = std::max(0.0, centre - half);
  r.hi = std::min(1.0, centre + half);
  return r;
}

double quantile_sorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = q * static_cast<double>(sorted.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(h));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (h - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

MeanEstimate bootstrap_mean(std::span<const double> values, uint64_t seed, int resamples,
                            double confidence) {
  MeanEstimate m;
  m.n = values.size();
  if (values.empty()) {
    m.mean = m.lo = m.hi = std::numeric_limits<double>::quiet_NaN();
    return m;
  }
  double sum = 0.0;
  for (double v : values) sum += v;
  const double nd = static_cast<double>(values.size());
  m.mean = sum / nd;
  // a constant sample (one value, or all equal) has a zero-width interval; skip the work
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  if (*lo_it == *hi_it) {
    m.lo = m.hi = *lo_it;
    return m;
  }
  SplitMix64 rng(seed);
  std::vector<double> means(static_cast<size_t>(resamples));
  for (double& mean : means) {
    double s = 0.0;
    for (size_t i = 0; i < values.size(); ++i) s += values[rng.below(values.size())];
    mean = s / nd;
  }
  std::sort(means.begin(), means.end());
  m.lo = quantile_sorted(means, (1.0 - confidence) / 2.0);
  m.hi = quantile_sorted(means, (1.0 + confidence) / 2.0);
  return m;
}

}  // namespace hribench::sweep
