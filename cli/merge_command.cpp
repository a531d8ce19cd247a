// hribench merge DIR1 DIR2 ... --out DIR
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.h"
#include "hribench/bench/merge.h"
#include "hribench/bench/results.h"
#include "hribench/bench/scenario_yaml.h"

namespace hribench::cli {
namespace {

struct MergeArgs {
  std::vector<std::string> inputs;
  std::string out;
};

void run(const MergeArgs& args) {
  std::vector<std::filesystem::path> dirs(args.inputs.begin(), args.inputs.end());
  bench::MergeOutcome outcome;
  try {
    outcome = bench::merge_sweep_dirs(dirs, args.out);
  } catch (const bench::ResultsError& e) {
    throw CommandError(kBadInput, e.what());
  } catch (const bench::ScenarioError& e) {
    throw CommandError(kBadInput, e.what());
  }
  fmt::print("{}: merged {} runs from {} shard(s); see {}/report.md\n", args.out, outcome.runs,
             outcome.inputs, args.out);
}

void add_merge_command(CLI::App& app) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Combine the output directories of `hribench sweep --shard K/N` (every K) into one: "
      "results.csv, report.md and sweep.expanded.yaml as an unsharded sweep writes them");
  cmd->add_option("dirs", args->inputs, "Shard output directories")->required();
  cmd->add_option("--out", args->out, "Output directory")->required();
  cmd->callback([args] { run(*args); });
}

const CommandRegistration kRegistration{55, add_merge_command};

}  // namespace
}  // namespace hribench::cli
