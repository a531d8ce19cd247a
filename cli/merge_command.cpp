// hribench merge DIR1 DIR2 ... --out DIR [--replays]
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "hribench/core/input_error.h"
#include "hribench/io/dir_lock.h"
#include "hribench/sweep/expansion.h"
#include "hribench/sweep/merge.h"
#include "hribench/sweep/spec.h"
#include "worst_replays.h"

namespace hribench::cli {
namespace {

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out;
  bool replays = false;
};

void run(const MergeArgs& args) {
  std::vector<std::filesystem::path> dirs(args.inputs.begin(), args.inputs.end());
  // no sweep or other merge may write DIR meanwhile; a DIR the lock made goes again when
  // the inputs turn out bad (nothing is written then)
  std::error_code ec;
  const bool existed = std::filesystem::exists(args.out, ec);
  std::optional<io::DirLock> lock;
  lock.emplace(args.out, "hribench merge");
  sweep::MergeOutcome outcome;
  try {
    outcome = sweep::merge_sweep_dirs(dirs, args.out);
  } catch (const core::InputError&) {
    lock.reset();
    if (!existed) std::filesystem::remove(args.out, ec);  // only when empty
    throw;
  }
  fmt::print("{}: merged {} runs from {} shard(s); see {}/report.md\n", args.out, outcome.runs,
             outcome.inputs, args.out);
  if (!args.replays) return;
  // the merged sweep.expanded.yaml is the whole sweep, base scenario inline
  const std::filesystem::path out(args.out);
  const sweep::Sweep sweep = sweep::load_sweep_file((out / "sweep.expanded.yaml").string());
  const size_t replays = write_worst_replays(out, sweep, sweep::expand_sweep(sweep));
  fmt::print("{}/worst: {} replays of the worst runs\n", args.out, replays);
}

void add_merge_command(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Combine the output directories of `hribench sweep --shard K/N` (every K) into one: "
      "results.csv, report.md and sweep.expanded.yaml as an unsharded sweep writes them");
  cmd->add_option("dirs", args->inputs, "Shard output directories")->required();
  cmd->add_option("--out", args->out, "Output directory")->required();
  cmd->add_flag("--replays", args->replays,
                "Also write the worst runs' replays under DIR/worst/, as `sweep --replays` does");
  cmd->callback([args] { run(*args); });
}

const CommandRegistration kRegistration{55, add_merge_command};

}  // namespace
}  // namespace hribench::cli
