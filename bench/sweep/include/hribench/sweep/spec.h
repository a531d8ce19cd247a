// Sweep files: a base scenario, the algorithms to compare, and what varies.
//
//   name: approach-speed
//   base: ../scenarios/paper-s1.yaml     # relative to the sweep file (or `scenario:` inline)
//   algorithms: [arm-first, base-first]
//   runs_per_point: 20
//   seed: 1
//   vary:
//     humans[0].path[0].speed_mps: {grid: [0.1, 0.3, 0.6, 1.2]}
//     sensors.dropout_prob: {uniform: [0.0, 0.1]}
//     humans[0].start: {around: [2.0, 0.0], radius_m: 0.3}
//
// The grid points are the Cartesian product of the `grid` entries (the first entry varies
// slowest). Each point is repeated runs_per_point times; a repetition draws its `uniform`
// and `around` values from its own stream, and every algorithm runs the same drawn scenario
// with the same seed (a paired comparison). docs/sweeps.md is the user's guide.
//
// This header reads and checks the file; expansion.h turns a Sweep into its runs.
#ifndef HRIBENCH_SWEEP_SPEC_H_
#define HRIBENCH_SWEEP_SPEC_H_

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/controller/algorithms.h"
#include "hribench/core/scenario.h"
#include "hribench/sweep/study_header.h"

namespace hribench::sweep {

/// How a varied path takes its values.
enum class VaryKind {
  kGrid,     ///< {grid: [v1, v2, ...]}: one grid axis; any values the key accepts.
  kUniform,  ///< {uniform: [lo, hi]}: a number drawn uniformly per repetition.
  kAround,   ///< {around: [x, y], radius_m: r}: a point drawn uniformly in a disc.
};

/// One entry of `vary:`.
struct VarySpec {
  std::string path;  ///< Scenario path as written, e.g. "humans[0].start".
  VaryKind kind = VaryKind::kGrid;
  std::vector<YAML::Node> grid;      ///< kGrid: the values, in order.
  double lo = 0.0;                   ///< kUniform: lower end.
  double hi = 0.0;                   ///< kUniform: upper end (>= lo).
  double center_x = 0.0;             ///< kAround: disc centre x, m.
  double center_y = 0.0;             ///< kAround: disc centre y, m.
  double radius_m = 0.0;             ///< kAround: disc radius, m (> 0).
  FileMark key_mark;                 ///< Where the path is written.
  FileMark value_mark;               ///< Where its value map is written.
  std::vector<FileMark> grid_marks;  ///< kGrid: where each value is written.
};

/// A parsed and validated sweep (the base scenario is valid; the varied values are checked
/// by expand_sweep, expansion.h).
struct Sweep {
  /// name (titles the report), base, scenario, algorithms and seed (the root of every run
  /// seed and every drawn value), as every study file has them.
  StudyHeader study;
  std::string source;  ///< The sweep file, as given (names it in errors).
  /// baseline: the algorithm (an index into `study.algorithms`) every other one is compared
  /// against; none: every pair of algorithms is compared.
  std::optional<size_t> baseline;
  int runs_per_point = 1;      ///< runs_per_point: repetitions of each grid point, >= 1.
  std::vector<VarySpec> vary;  ///< vary: in file order.

  /// Grid points: the product of the grid sizes (1 without grid entries).
  size_t num_points() const;
  /// (point, repetition) pairs: num_points() * runs_per_point.
  size_t num_replicates() const;
  /// Runs: num_replicates() * the number of algorithms.
  size_t num_runs() const;
  /// Index of each grid entry's value at a point (one per vary entry; 0 for random kinds).
  std::vector<size_t> grid_indices(size_t point_id) const;
  /// The paired comparisons, as (algorithm, reference) indices into `study.algorithms`, each
  /// read as algorithm - reference: with a baseline B, (a, B) for every other a in list
  /// order; without, every pair (j, i) with i < j, ordered by i then j (two algorithms:
  /// the second minus the first).
  std::vector<std::pair<size_t, size_t>> comparisons() const;
};

/// Reads a sweep file; `base:` is resolved against the file's folder. Errors (in the sweep
/// or in its base scenario) are core::YamlError naming the file, line and column.
Sweep load_sweep_file(const std::string& path);

/// Reads a parsed sweep document; `source` names it in errors and `base_dir` resolves
/// `base:`. Throws core::YamlError.
Sweep parse_sweep(const YAML::Node& root, const std::string& source,
                  const std::filesystem::path& base_dir);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_SPEC_H_
