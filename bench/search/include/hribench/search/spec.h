// Search files: a base scenario, the algorithms to search, the bounds of what a person may
// do, an objective and a budget of runs. A sweep file's cousin (the same `name`,
// `base`/`scenario`, `algorithms`, `seed` and `vary` paths), with bounds instead of grids:
//
//   name: blind-spot
//   base: ../scenarios/fast-walker.yaml
//   algorithms: [arm-first, base-first]
//   seed: 1
//   budget: 400                              # runs per algorithm
//   objective: {minimize: min_clearance_m}   # or {maximize: contact_time_s}
//   vary:
//     humans[0].start: {polar: {center: [0, 0], distance_m: [1.0, 3.0], bearing_deg: [0, 360]}}
//     humans[0].path[0].speed_mps: {range: [0.1, 1.6]}
//
// docs/search.md is the user's guide; this header reads and checks the file.
#ifndef HRIBENCH_SEARCH_SPEC_H_
#define HRIBENCH_SEARCH_SPEC_H_

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/controller/algorithms.h"
#include "hribench/core/scenario.h"
#include "hribench/sim/geometry.h"
#include "hribench/sweep/scenario_path.h"
#include "hribench/sweep/spec.h"
#include "hribench/sweep/study_header.h"

namespace hribench::search {

using sweep::FileMark;

/// How a varied path takes its values.
enum class BoundKind {
  kRange,  ///< {range: [lo, hi]}: a number in [lo, hi].
  kPolar,  ///< {polar: {center, distance_m, bearing_deg}}: a point at a distance and bearing.
};

/// One entry of `vary:`: a scenario path and the bounds of its value.
struct Bound {
  std::string path;                    ///< Scenario path as written, e.g. "humans[0].start".
  std::vector<sweep::PathStep> steps;  ///< The path, split.
  BoundKind kind = BoundKind::kRange;
  double lo = 0.0;                ///< kRange: lower end.
  double hi = 0.0;                ///< kRange: upper end (>= lo).
  double center_x = 0.0;          ///< kPolar: centre x, m.
  double center_y = 0.0;          ///< kPolar: centre y, m.
  double distance_lo_m = 0.0;     ///< kPolar: least distance from the centre, m (>= 0).
  double distance_hi_m = 0.0;     ///< kPolar: greatest distance, m (>= distance_lo_m).
  double bearing_lo_deg = 0.0;    ///< kPolar: first bearing, deg CCW from the world's +x.
  double bearing_hi_deg = 360.0;  ///< kPolar: last bearing, deg (lo <= hi <= lo + 360).
  FileMark key_mark;              ///< Where the path is written.
  FileMark value_mark;            ///< Where its bounds are written.

  /// Unit-cube coordinates this entry takes: 1 for a range, 2 (distance, bearing) for polar.
  size_t dims() const { return kind == BoundKind::kRange ? 1 : 2; }
  /// Whether coordinate `k` of this entry wraps around (a polar bearing spanning 360 deg).
  bool periodic(size_t k) const;
};

/// What the search looks for.
struct Objective {
  bool maximize = false;                   ///< maximize: METRIC (else minimize: METRIC).
  std::string metric = "min_clearance_m";  ///< A numeric metric of summary.json.
  size_t metric_index = 0;                 ///< Its index in sweep::result_metric_names().
};

/// A parsed and validated search. Every key's unit, default and range: docs/search.md.
struct Search {
  /// name (titles the report, names the worst scenarios), base, scenario, algorithms and
  /// seed (the root of every proposal stream), as every study file has them.
  sweep::StudyHeader study;
  std::string source;             ///< The search file, as given (names it in errors).
  size_t budget = 200;            ///< budget: runs per algorithm of the cross-entropy method.
  size_t population = 0;          ///< population: runs per iteration (default_population(budget)).
  bool population_given = false;  ///< Whether the file gives `population`.
  double elite_fraction = 0.2;    ///< elite_fraction: share of an iteration that refits, (0, 1).
  double smoothing = 0.7;         ///< smoothing: weight of the new fit, (0, 1].
  double min_sd = 0.02;           ///< min_sd: floor of each spread, in units of the bound's span.
  bool random_baseline = true;    ///< random_baseline: also run a random search, same budget.
  Objective objective;            ///< objective: default {minimize: min_clearance_m}.
  sim::Box room{{-5.0, -5.0}, {5.0, 5.0}};  ///< room: [[x0, y0], [x1, y1]], m.
  double max_person_speed_mps = 2.5;        ///< max_person_speed_mps: (0, 2.5].
  std::vector<Bound> vary;                  ///< vary: in file order; at least one.

  /// Unit-cube dimensions of the search: the sum of the entries' dims().
  size_t dims() const;
  /// CEM iterations: ceil(budget / population).
  size_t iterations() const { return (budget + population - 1) / population; }
};

/// population when the file gives none: a tenth of the budget, at least 8 (and at most the
/// budget): 10 iterations, each large enough to fit a spread from its elites.
size_t default_population(size_t budget);

/// Reads a search file; `base:` is resolved against the file's folder. Errors (in the file
/// or its base scenario) are core::YamlError naming the file, line and column.
Search load_search_file(const std::string& path);

/// Reads a parsed search document; `source` names it in errors, `base_dir` resolves `base:`.
Search parse_search(const YAML::Node& root, const std::string& source,
                    const std::filesystem::path& base_dir);

/// search.expanded.yaml: the search with its base scenario inline and every default written
/// out, plus an `expanded:` section (version, note) that readers ignore. A directory holds
/// one search: a resume compares this text with the one it finds.
std::string search_expanded_yaml(const Search& search);

}  // namespace hribench::search

#endif  // HRIBENCH_SEARCH_SPEC_H_
