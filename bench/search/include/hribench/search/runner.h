// Running a search into a directory: the cross-entropy method per algorithm, a random
// search with the same budget beside it, runs on --jobs threads, and resume.
//
// Every run is a pure function of its case (the base scenario's seed is every run's seed),
// and every case is a pure function of the search file and the objectives of the earlier
// iterations: case j of CEM iteration k is drawn from stream derive_seed(derive_seed(seed ^
// salt, k), j) of the distribution fitted to iteration k-1's elites. So a resume that reads
// the objectives back from DIR/runs.csv draws the very cases an uninterrupted search draws,
// and the result does not depend on --jobs.
//
// Crash safety is the sweep's (sweep/runner.h): runs.csv is appended one complete line per
// write(2) and fdatasync'd after every iteration; a torn last line is dropped on resume; once
// every run is done it is rewritten in run_id order, so a resumed search leaves the same bytes.
#ifndef HRIBENCH_SEARCH_RUNNER_H_
#define HRIBENCH_SEARCH_RUNNER_H_

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hribench/controller/algorithms.h"
#include "hribench/core/scenario.h"
#include "hribench/search/space.h"
#include "hribench/search/spec.h"

namespace hribench::search {

/// How run_search runs.
struct SearchOptions {
  std::filesystem::path out_dir;  ///< DIR: runs.csv, search.expanded.yaml.
  int jobs = 0;                   ///< Worker threads; 0: the core count.
  bool progress = false;          ///< Print a progress line per iteration on stderr.
  /// When set and true, workers finish the runs in flight and run_search returns early
  /// (a signal handler sets it). nullptr: never stop.
  const std::atomic<bool>* stop = nullptr;
  /// Stop as `stop` does once this many runs were done now (0: never); for the resume tests.
  size_t stop_after_runs = 0;
};

/// One case of a search: where in the cube, its values and scenario, and its objective.
struct Case {
  UnitPoint u;                      ///< The point.
  std::vector<std::string> cells;   ///< Its values as runs.csv writes them.
  core::Scenario scenario;          ///< The plausible scenario (the base's algorithm).
  std::optional<double> objective;  ///< The metric of its run; nullopt: null (or not run).
  bool done = false;                ///< Whether it has run.
};

/// The search of one algorithm.
struct AlgorithmSearch {
  controller::AlgorithmId algorithm = controller::AlgorithmId::kArmFirst;
  std::vector<Case> cem;     ///< The CEM's cases, in run order (budget of them when complete).
  std::vector<Case> random;  ///< The random search's, same budget (empty without a baseline).
  size_t worst_cem = 0;      ///< Index of the CEM's worst case (the lowest index among ties).
  size_t worst_random = 0;   ///< Index of the random search's worst case.
};

/// What run_search did.
struct SearchOutcome {
  size_t total_runs = 0;                    ///< Runs of the whole search.
  size_t resumed = 0;                       ///< Runs found done in DIR/runs.csv.
  size_t ran = 0;                           ///< Runs done now.
  bool torn_row_dropped = false;            ///< A torn last row was found and dropped.
  bool complete = false;                    ///< Every run is done.
  double wall_s = 0.0;                      ///< Wall time spent running, s.
  int jobs = 1;                             ///< Worker threads used.
  std::vector<AlgorithmSearch> algorithms;  ///< Per algorithm, in the file's order.
};

/// The search's score of an objective value: lower is worse for the robot (the metric for
/// minimize, its negative for maximize); a null is never the worst (+inf).
double score(const Search& search, const std::optional<double>& objective);

/// Runs what DIR does not hold yet. A DIR that holds another search, or a runs.csv that is
/// damaged other than in its last line or does not match the cases it should hold, throws
/// sweep::ResultsError before anything is written.
SearchOutcome run_search(const Search& search, const SearchOptions& options);

/// The search without a directory, on `jobs` threads (0: the core count), for the tests.
/// Its cases and objectives are run_search's.
SearchOutcome run_search_in_memory(const Search& search, int jobs);

}  // namespace hribench::search

#endif  // HRIBENCH_SEARCH_RUNNER_H_
