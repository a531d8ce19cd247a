// hribench export RUN_DIR --mcap FILE [--scenario FILE]
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/core/csv.h"
#include "hribench/io/files.h"
#include "hribench/view/mcap_export.h"
#include "hribench/view/replay.h"

namespace hribench::cli {
namespace {

struct ExportArgs {
  std::string run;
  std::string mcap;
  std::string scenario;
};

void export_run(const ExportArgs& args) {
  std::optional<core::Scenario> scenario;
  if (!args.scenario.empty()) scenario = load_scenario(args.scenario, {});
  // a malformed run throws core::InputError, reported at the edge (exit status 2)
  const std::string bytes = view::run_mcap(args.run, scenario ? &*scenario : nullptr);
  io::write_file_atomic(args.mcap, bytes);
  fmt::print("{}: MCAP of {} ({} bytes)\n", args.mcap, args.run, bytes.size());
}

void add_export_command(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a run directory as an MCAP file for Foxglove or Lichtblick (docs/viewing.md)");
  cmd->add_option("run_dir", args->run, "Run directory (trace.csv, events.csv, summary.json)")
      ->required();
  cmd->add_option("--mcap", args->mcap, "Output MCAP file")->required();
  cmd->add_option("--scenario", args->scenario,
                  "The run's scenario file: people's radii, boxes and walls (without it: "
                  "default radius, no obstacles)");
  cmd->callback([args] { export_run(*args); });
}

const CommandRegistration kRegistration{38, add_export_command};

}  // namespace
}  // namespace hribench::cli
