// The cross-entropy method's distribution: sampling and refitting.
#include "hribench/search/cem.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hribench::search {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// x wrapped into [0, 1).
double wrap01(double x) {
  const double w = x - std::floor(x);
  return w >= 1.0 ? 0.0 : w;
}

/// x - m on the circle of circumference 1, in [-0.5, 0.5).
double circular_offset(double x, double m) {
  return wrap01(x - m + 0.5) - 0.5;
}

}  // namespace

double standard_normal(sweep::SplitMix64& rng) {
  const double u1 = 1.0 - rng.uniform01();  // (0, 1]: log is finite
  const double u2 = rng.uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

Distribution::Distribution(std::vector<bool> periodic)
    : periodic_(std::move(periodic)),
      mean_(periodic_.size(), 0.5),
      sd_(periodic_.size(), 1.0 / std::sqrt(12.0)) {}

UnitPoint Distribution::sample(sweep::SplitMix64& rng) const {
  UnitPoint u(mean_.size());
  for (size_t k = 0; k < u.size(); ++k) {
    if (uniform_) {
      u[k] = rng.uniform01();
      continue;
    }
    const double x = mean_[k] + sd_[k] * standard_normal(rng);
    u[k] = periodic_[k] ? wrap01(x) : std::clamp(x, 0.0, 1.0);
  }
  return u;
}

void Distribution::refit(const std::vector<UnitPoint>& elites, double smoothing, double min_sd,
                         const UnitPoint* centre) {
  const double n = static_cast<double>(elites.size());
  for (size_t k = 0; k < mean_.size(); ++k) {
    double m = 0.0;
    if (centre != nullptr) {
      m = (*centre)[k];
    } else if (periodic_[k]) {
      // circular mean, then the spread of the offsets from it
      double s = 0.0, c = 0.0;
      for (const auto& e : elites) {
        s += std::sin(kTwoPi * e[k]);
        c += std::cos(kTwoPi * e[k]);
      }
      m = wrap01(std::atan2(s, c) / kTwoPi);
    } else {
      for (const auto& e : elites) m += e[k];
      m /= n;
    }
    double var = 0.0;
    for (const auto& e : elites) {
      const double d = periodic_[k] ? circular_offset(e[k], m) : e[k] - m;
      var += d * d;
    }
    const double sd = std::sqrt(var / n);
    if (periodic_[k]) {
      mean_[k] = wrap01(mean_[k] + smoothing * circular_offset(m, mean_[k]));
    } else {
      mean_[k] = smoothing * m + (1.0 - smoothing) * mean_[k];
    }
    sd_[k] = std::max(min_sd, smoothing * sd + (1.0 - smoothing) * sd_[k]);
  }
  uniform_ = false;
}

}  // namespace hribench::search
