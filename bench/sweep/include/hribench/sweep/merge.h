// Merging shard outputs: the results of `hribench sweep --shard K/N` for every K, combined
// into what one unsharded sweep writes.
#ifndef HRIBENCH_SWEEP_MERGE_H_
#define HRIBENCH_SWEEP_MERGE_H_

#include <cstddef>
#include <filesystem>
#include <vector>

namespace hribench::sweep {

/// What merge_sweep_dirs combined.
struct MergeOutcome {
  size_t inputs = 0;  ///< Directories read.
  size_t runs = 0;    ///< Runs in the merged results.csv (the whole sweep).
};

/// Reads DIR/sweep.expanded.yaml and DIR/results.csv of every input, checks that they are
/// slices of one sweep written by this hribench version, that no run appears twice and
/// that together they hold every run, then writes OUT/sweep.expanded.yaml, OUT/results.csv
/// and the report, equal to those of the unsharded sweep. Inputs that disagree, overlap or
/// leave runs out throw ResultsError (or ScenarioError for a damaged sweep.expanded.yaml)
/// before anything is written.
MergeOutcome merge_sweep_dirs(const std::vector<std::filesystem::path>& inputs,
                              const std::filesystem::path& out, bool report = true);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_MERGE_H_
