// hribench figures RUN_DIR --scenario FILE [--out DIR]: the Fig. 7 / Fig. 8 panels of any
// run directory (hribench run, hribench fil, a demo run, a recording), drawn from its
// trace.csv, summary.json and events.csv.
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/core/csv.h"
#include "hribench/core/scenario_fit.h"
#include "hribench/io/files.h"
#include "hribench/plot/figure_report.h"
#include "hribench/repro/figure_data.h"
#include "hribench/repro/panels.h"

namespace hribench::cli {
namespace {

struct FiguresArgs {
  std::string run_dir;
  std::string scenario;
  std::string out;
};

void figures(const FiguresArgs& args) {
  // read and check everything before anything is written
  const std::filesystem::path run_dir = args.run_dir;
  if (!std::filesystem::is_directory(run_dir)) {
    throw CommandError(kBadInput, fmt::format("{}: not a run directory", args.run_dir));
  }
  // a malformed trace.csv or summary.json throws core::InputError, reported at the edge
  const repro::FigureRun run = repro::read_figure_run(run_dir);
  const core::Scenario scenario = load_scenario(args.scenario, {});
  const std::string trace = (run_dir / "trace.csv").string();
  if (run.trace.size() < 2) {
    throw CommandError(kBadInput, fmt::format("{}: the figures need two rows or more", trace));
  }
  core::check_scenario_fits_run(scenario,
                                {run_dir, run.scenario, run.trace.front().people_m.size()});

  // the panels' scripts read trace.csv beside them: a separate --out gets its own copy
  const std::filesystem::path out = args.out.empty() ? run_dir : std::filesystem::path(args.out);
  std::filesystem::create_directories(out);
  std::error_code ec;
  if (!std::filesystem::equivalent(out, run_dir, ec)) {
    io::write_file_atomic(out / "trace.csv", io::read_file(run_dir / "trace.csv").value_or(""));
  }
  const auto drawn = repro::draw_run_figures(out, scenario, run);
  fmt::print("{}: {} {}: figure data steps.csv, motion.csv, circles.csv, cones.csv\n", out.string(),
             run.scenario, run.algorithm);
  for (const plot::FigureFiles& f : drawn) plot::print_figure_files(f);
}

void add_figures_command(CLI::App& app) {
  auto args = std::make_shared<FiguresArgs>();
  CLI::App* cmd = app.add_subcommand(
      "figures",
      "Draw the Fig. 7 / Fig. 8 panels (paths, clearance, reaction) of a run directory from "
      "its trace.csv, summary.json and events.csv");
  cmd->add_option("run_dir", args->run_dir, "Run directory (hribench run, fil, demo or record)")
      ->required();
  cmd->add_option("--scenario", args->scenario,
                  "The scenario file the run was made from (required): a run directory does "
                  "not hold the geometry the panels draw (robot and person radii, sensor cones)")
      ->required();
  cmd->add_option("--out", args->out,
                  "Output directory (default: RUN_DIR); it gets a copy of trace.csv, which the "
                  "panels' scripts read");
  cmd->callback([args] { figures(*args); });
}

const CommandRegistration kRegistration{25, add_figures_command};

}  // namespace
}  // namespace hribench::cli
