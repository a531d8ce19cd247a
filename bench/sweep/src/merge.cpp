// hribench merge: shard directories into one sweep directory.
#include "hribench/sweep/merge.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/core/version.h"
#include "hribench/io/files.h"
#include "hribench/sweep/expansion.h"
#include "hribench/sweep/report.h"
#include "hribench/sweep/results.h"

namespace hribench::sweep {

MergeOutcome merge_sweep_dirs(const std::vector<std::filesystem::path>& inputs,
                              const std::filesystem::path& out, bool report) {
  if (inputs.empty()) throw ResultsError("merge", 0, "no shard directories given");
  MergeOutcome outcome;
  outcome.inputs = inputs.size();
  std::optional<Sweep> sweep;
  std::string canonical;
  std::filesystem::path first_dir;
  std::vector<ResultRow> rows;
  std::vector<std::string> owner;  // the input that holds each run, for messages

  for (const auto& dir : inputs) {
    const std::filesystem::path expanded = dir / "sweep.expanded.yaml";
    if (!std::filesystem::is_regular_file(expanded)) {
      throw ResultsError(expanded.string(), 0,
                         "not found: is this a directory written by `hribench sweep`?");
    }
    // the version that wrote the shard must be this one, or the merged report would lie
    const YAML::Node version = YAML::LoadFile(expanded.string())["expanded"]["version"];
    if (!version || !version.IsScalar() || version.Scalar() != core::kVersion) {
      throw ResultsError(
          expanded.string(), 0,
          fmt::format("written by hribench {}, but this is {}; merge with the "
                      "version that ran the shards",
                      version && version.IsScalar() ? version.Scalar() : "?", core::kVersion));
    }
    Sweep s = load_sweep_file(expanded.string());
    const std::string text = sweep_expanded_yaml(s);
    if (!sweep) {
      sweep = std::move(s);
      canonical = text;
      first_dir = dir;
      owner.assign(sweep->num_runs(), "");
    } else if (text != canonical) {
      throw ResultsError(expanded.string(), 0,
                         fmt::format("a shard of a different sweep than {} (the sweep files, "
                                     "seeds or base scenarios differ)",
                                     first_dir.string()));
    }
    const std::filesystem::path results = dir / "results.csv";
    if (!std::filesystem::is_regular_file(results)) {
      throw ResultsError(results.string(), 0, "not found: the shard has not started");
    }
    ResultsFile found = read_results_file(results, *sweep, /*allow_torn_tail=*/false);
    for (auto& r : found.rows) {
      if (!owner[r.run_id].empty()) {
        throw ResultsError(
            results.string(), 0,
            fmt::format("run {} is also in {}: the shards overlap", r.run_id, owner[r.run_id]));
      }
      owner[r.run_id] = dir.string();
      rows.push_back(std::move(r));
    }
  }
  if (rows.size() != sweep->num_runs()) {
    size_t missing = 0;
    while (!owner[missing].empty()) ++missing;
    throw ResultsError(
        "merge", 0,
        fmt::format("the shards hold {} of the sweep's {} runs (run {} is missing, for one): "
                    "finish every shard (run its command again to resume) and merge them all",
                    rows.size(), sweep->num_runs(), missing));
  }
  std::filesystem::create_directories(out);
  io::write_file_atomic(out / "sweep.expanded.yaml", canonical, io::Durability::kSynced);
  io::write_file_atomic(out / "results.csv", results_csv_text(*sweep, rows),
                        io::Durability::kSynced);
  if (report) write_sweep_report(out, *sweep, rows, Shard{});
  outcome.runs = rows.size();
  return outcome;
}

}  // namespace hribench::sweep
