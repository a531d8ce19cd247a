// A sweep's runs: every (grid point, repetition) pair as a validated scenario, the seed of
// each, the slice of them a shard runs, and sweep.expanded.yaml, the sweep written out in
// full. spec.h reads the sweep file.
#ifndef HRIBENCH_SWEEP_EXPANSION_H_
#define HRIBENCH_SWEEP_EXPANSION_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/core/scenario.h"
#include "hribench/sweep/spec.h"

namespace hribench::sweep {

/// The seed of every run of replicate `replicate` (= point_id * runs_per_point +
/// repetition): derive_seed(sweep seed, replicate), the same for every algorithm.
uint64_t replicate_seed(uint64_t sweep_seed, size_t replicate);

/// One (grid point, repetition) pair: the scenario every algorithm of the pair runs.
struct Replicate {
  size_t point_id = 0;              ///< Grid point.
  size_t repetition = 0;            ///< 0 .. runs_per_point-1.
  uint64_t seed = 0;                ///< replicate_seed(); also the scenario's seed.
  std::vector<std::string> values;  ///< One results.csv cell per vary entry.
  core::Scenario scenario;          ///< Validated; algorithm left at the base's.
};

/// Every replicate, in order, each scenario validated by parse_scenario. A path that the
/// schema lacks, an index past the end of a list or a value the scenario rejects is a
/// core::YamlError at the offending `vary` key or value of the sweep file.
std::vector<Replicate> expand_sweep(const Sweep& sweep);

/// run_id = replicate * algorithms + algorithm index: the replicate of a run.
inline size_t run_replicate(const Sweep& sweep, size_t run_id) {
  return run_id / sweep.study.algorithms.size();
}
/// The index into sweep.study.algorithms of a run.
inline size_t run_algorithm(const Sweep& sweep, size_t run_id) {
  return run_id % sweep.study.algorithms.size();
}

/// A slice of a sweep: shard `index` (1-based) of `count`. Shard K of N runs the replicates
/// [floor((K-1) R / N), floor(K R / N)) of the R replicates, every algorithm of each, so the
/// pairs of a paired comparison never straddle two shards. {1, 1} is the whole sweep.
struct Shard {
  size_t index = 1;  ///< K, 1 .. count.
  size_t count = 1;  ///< N, >= 1.

  /// First replicate of the shard. (The product is taken in 128 bits, so it cannot wrap.)
  size_t first_replicate(size_t replicates) const { return slice_end(index - 1, replicates); }
  /// One past the last replicate of the shard.
  size_t end_replicate(size_t replicates) const { return slice_end(index, replicates); }
  /// Whether this is the whole sweep.
  bool whole() const { return count == 1; }
  /// Field-by-field equality.
  bool operator==(const Shard&) const = default;

 private:
  /// floor(k * replicates / count), exact for any k <= count.
  size_t slice_end(size_t k, size_t replicates) const {
    // __extension__: a GCC and Clang type that -Wpedantic would flag
    __extension__ typedef unsigned __int128 Wide;
    const Wide product = static_cast<Wide>(k) * replicates;
    return static_cast<size_t>(product / count);
  }
};

/// The largest shard count N that parse_shard accepts (as many as a sweep may have runs).
constexpr size_t kMaxShards = 1'000'000;

/// Parses "K/N" (1 <= K <= N <= kMaxShards); nullopt when malformed.
std::optional<Shard> parse_shard(const std::string& text);

/// sweep.expanded.yaml: the sweep with the base scenario inline and every default written
/// out, plus an `expanded:` section (version, counts, the grid points, and the shard when
/// `shard` is not the whole sweep) that readers ignore. It is itself a sweep file that
/// reproduces the same runs.
std::string sweep_expanded_yaml(const Sweep& sweep, const Shard& shard = {});

/// A results.csv cell for a YAML value: a scalar's text, a list as "[a, b]".
std::string value_cell(const YAML::Node& value);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_EXPANSION_H_
