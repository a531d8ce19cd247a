// hribench view RUN_DIR [RUN_DIR ...] [--scenario FILE ...] [--out FILE]
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/core/csv.h"
#include "hribench/view/replay.h"

namespace hribench::cli {
namespace {

struct ViewArgs {
  std::vector<std::string> runs;
  std::vector<std::string> scenarios;
  std::string out;
};

void write_view(const ViewArgs& args) {
  if (!args.scenarios.empty() && args.scenarios.size() != 1 &&
      args.scenarios.size() != args.runs.size()) {
    throw CommandError(
        kBadInput, fmt::format("--scenario: give one for all the runs or one per run ({} run(s), "
                               "{} scenario(s))",
                               args.runs.size(), args.scenarios.size()));
  }
  // everything is read and checked before the page is written, so bad input writes nothing
  std::vector<core::Scenario> scenarios;
  for (const std::string& path : args.scenarios) scenarios.push_back(load_scenario(path, {}));
  std::vector<nlohmann::json> runs;
  for (size_t i = 0; i < args.runs.size(); ++i) {
    const core::Scenario* scenario =
        scenarios.empty() ? nullptr : &scenarios[scenarios.size() == 1 ? 0 : i];
    // a malformed run throws core::InputError, reported at the edge (exit status 2)
    runs.push_back(view::load_replay_run(args.runs[i], scenario));
  }
  const std::filesystem::path out = args.out.empty()
                                        ? std::filesystem::path(args.runs.front()) / "replay.html"
                                        : std::filesystem::path(args.out);
  view::write_replay(out, runs);
  fmt::print("{}: replay of {} run{}\n", out.string(), runs.size(), runs.size() == 1 ? "" : "s");
}

void add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write a self-contained HTML replay of one or more run directories (several: side by "
      "side on one clock); open it in a browser, nothing is fetched");
  cmd->add_option("run_dir", args->runs, "Run directories (trace.csv, events.csv, summary.json)")
      ->required();
  cmd->add_option("--scenario", args->scenarios,
                  "The runs' scenario file, once for all runs or once per run, for the "
                  "geometry. Without it: no walls or boxes, people drawn with the default "
                  "0.2 m radius, the default platform (0.25 m rim, 30 deg cones, 4 m range) "
                  "and summary.json's safe distance")
      ->expected(1)  // one file per --scenario, so the run directories after it stay runs
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--out", args->out, "Output file (default: the first RUN_DIR/replay.html)");
  cmd->callback([args] { write_view(*args); });
}

const CommandRegistration kRegistration{36, add_view_command};

}  // namespace
}  // namespace hribench::cli
