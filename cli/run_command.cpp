// hribench run SCENARIO.yaml [--algorithm NAME] [--seed N] [--out DIR]
//              [--reference-step | --adaptive-step]
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/core/run_dir.h"
#include "hribench/core/runner.h"

namespace hribench::cli {
namespace {

struct RunArgs {
  std::string scenario;
  ScenarioOverrides overrides;
  std::string out;
  bool reference_step = false;
  bool adaptive_step = false;
};

void run(const RunArgs& args) {
  core::Scenario scenario = load_scenario(args.scenario, args.overrides);
  if (args.adaptive_step) scenario.step_mode = core::StepMode::kAdaptive;
  if (args.reference_step) scenario.step_mode = core::StepMode::kReference;
  const std::filesystem::path dir =
      args.out.empty() ? default_run_dir(scenario) : std::filesystem::path(args.out);
  const core::RunOutput result = core::run_native(scenario);
  core::write_run_dir(dir, result);
  print_run_line(dir, result);
}

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run one scenario natively; write DIR/trace.csv, DIR/summary.json, DIR/events.csv, "
      "DIR/missed_pings.csv");
  cmd->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  add_override_options(*cmd, args->overrides);
  cmd->add_option("--out", args->out, "Output directory (default: out/<scenario>-<algorithm>)")
      ->check(kNonEmpty);
  CLI::Option* reference = cmd->add_flag(
      "--reference-step", args->reference_step,
      "Step the world on the fixed 1 ms grid throughout: the reference the adaptive step is "
      "tested against");
  cmd->add_flag(
         "--adaptive-step", args->adaptive_step,
         "Step the world in long steps where nothing can change an outcome, on the 1 ms "
         "grid elsewhere: same events, clearances within 1 mm (docs/performance.md); the default")
      ->excludes(reference);
  cmd->callback([args] { run(*args); });
}

const CommandRegistration kRegistration{10, add_run_command};

}  // namespace
}  // namespace hribench::cli
