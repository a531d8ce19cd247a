// The cross-entropy method's sampling distribution on the unit cube: independent normal
// coordinates (Rubinstein and Kroese, "The Cross-Entropy Method", 2004, section 3.4), each
// refitted to an iteration's elite cases and smoothed with the previous fit. A coordinate
// that wraps (a bearing over a full turn) is fitted on the circle.
#ifndef HRIBENCH_SEARCH_CEM_H_
#define HRIBENCH_SEARCH_CEM_H_

#include <vector>

#include "hribench/search/space.h"
#include "hribench/sweep/stats.h"

namespace hribench::search {

/// The sampling distribution of one CEM iteration.
class Distribution {
 public:
  /// The first iteration's: uniform on [0, 1]^d (a random search); `periodic[k]` says
  /// whether coordinate k wraps.
  explicit Distribution(std::vector<bool> periodic);

  /// A point: uniform for the first iteration; else mean + sd * N(0, 1) per coordinate,
  /// wrapped into [0, 1) when periodic and clipped to [0, 1] otherwise (a projection onto
  /// the bounds, so a bound the optimum lies on is reached).
  UnitPoint sample(sweep::SplitMix64& rng) const;

  /// Refits to `elites` (at least one): new = smoothing * fit + (1 - smoothing) * old, for
  /// the means and the spreads; each spread at least `min_sd`. The uniform start counts as
  /// mean 0.5 and spread 1/sqrt(12). The fit's mean is the elites' mean, or `centre` when
  /// given, and its spread the root mean square offset of the elites from that mean.
  void refit(const std::vector<UnitPoint>& elites, double smoothing, double min_sd,
             const UnitPoint* centre = nullptr);

  const std::vector<double>& mean() const { return mean_; }  ///< Per coordinate.
  const std::vector<double>& sd() const { return sd_; }      ///< Per coordinate.
  bool uniform() const { return uniform_; }                  ///< Still the first iteration's.

 private:
  std::vector<bool> periodic_;
  std::vector<double> mean_, sd_;
  bool uniform_ = true;
};

/// A standard normal number from two uniforms of `rng` (Box-Muller).
double standard_normal(sweep::SplitMix64& rng);

}  // namespace hribench::search

#endif  // HRIBENCH_SEARCH_CEM_H_
