// What a finished search leaves in its directory besides runs.csv: progress.csv and its
// figure, the worst case of each algorithm as a scenario file with its run directory, the
// worst of all as worst.yaml and worst/, and report.md.
#ifndef HRIBENCH_SEARCH_REPORT_H_
#define HRIBENCH_SEARCH_REPORT_H_

#include <filesystem>
#include <string>
#include <vector>

#include "hribench/core/scenario.h"
#include "hribench/core/world_driver.h"
#include "hribench/search/runner.h"

namespace hribench::search {

/// A worst case, written out.
struct WorstCase {
  std::string label;              ///< The algorithm's name; "worst" for the worst of all.
  std::filesystem::path yaml;     ///< Its scenario file (worst-ALG.yaml, worst.yaml).
  std::filesystem::path run_dir;  ///< Its run directory, with a trace (worst-ALG/, worst/).
  core::Scenario scenario;        ///< The scenario, with the algorithm set.
  core::RunOutput run;            ///< Its run, traced.
  bool by_random = false;         ///< Found by the random search rather than the CEM.
};

/// The case an algorithm's search counts as its worst: the CEM's, unless the random
/// search's is strictly worse.
const Case& worst_case(const Search& search, const AlgorithmSearch& as, bool* by_random = nullptr);

/// progress.csv: per CEM iteration, `iteration, runs` (runs done by its end) and, per
/// algorithm, the worst objective so far of the CEM (`cem_ALG`) and of the random search after
/// as many runs (`random_ALG`, empty without a baseline).
std::string progress_csv(const Search& search, const SearchOutcome& outcome);

/// The scenario file of a worst case: a comment saying what found it, then the scenario in
/// full (name SEARCH-worst-ALG, the algorithm set), runnable as is with `hribench run`.
std::string worst_yaml_text(const Search& search, const AlgorithmSearch& as);

/// Writes progress.csv, progress.png/.svg/.gp, worst-ALG.yaml and worst-ALG/ per algorithm,
/// worst.yaml and worst/, and report.md into `dir`. The run directories are re-runs with a
/// trace; a re-run whose objective differs from the search's throws std::logic_error (a
/// run must be a pure function of its scenario). Returns the worst cases, the worst of all
/// last, for the command to draw their figures.
std::vector<WorstCase> write_search_outputs(const std::filesystem::path& dir, const Search& search,
                                            const SearchOutcome& outcome);

}  // namespace hribench::search

#endif  // HRIBENCH_SEARCH_REPORT_H_
