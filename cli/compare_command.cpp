// hribench compare RUN_A RUN_B [RUN...] [--scenario FILE] [--out DIR] [--force-different]
//
// Runs of one scenario side by side (a lab run and a simulated one, native and FIL, two
// algorithms): compare.md and compare.csv (the metrics and their differences),
// compare-events.csv (the event sequences aligned) and the Fig. 7/8 panels overlaid.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/core/scenario_fit.h"
#include "hribench/plot/figure_report.h"
#include "hribench/repro/compare.h"

namespace hribench::cli {
namespace {

struct CompareArgs {
  std::vector<std::string> runs;
  std::string scenario;
  std::string out = "out/compare";
  bool force_different = false;
};

// "A", "B", ..., "Z", then "R27", "R28", ...
std::string run_label(size_t i) {
  return i < 26 ? std::string(1, static_cast<char>('A' + i)) : fmt::format("R{}", i + 1);
}

void compare(const CompareArgs& args) {
  // every run read and checked before anything is written
  std::vector<repro::CompareRun> runs;
  for (size_t i = 0; i < args.runs.size(); ++i) {
    runs.push_back(repro::read_compare_run(args.runs[i], run_label(i)));
  }
  repro::check_comparable(runs, args.force_different);
  const size_t people = runs.front().figure.trace.front().people_m.size();
  core::Scenario scenario;
  if (!args.scenario.empty()) {
    scenario = load_scenario(args.scenario, {});
    core::check_scenario_fits_run(
        scenario, {runs.front().dir, runs.front().figure.scenario, people}, args.force_different);
  } else {
    // without a scenario file: the platform's default geometry, default-sized people
    scenario.humans.resize(people);
  }

  const repro::ComparisonFiles files = repro::write_comparison(args.out, scenario, runs);
  fmt::print("{}: {} runs of {}\n", args.out, runs.size(), runs.front().figure.scenario);
  for (const repro::CompareRun& r : runs) {
    fmt::print("  {}: {} ({})\n", r.label, r.dir.string(), r.figure.algorithm);
  }
  fmt::print("  {}, {}, {}\n", files.markdown.filename().string(),
             files.metrics.filename().string(), files.events.filename().string());
  for (const plot::FigureFiles& f : files.figures) plot::print_figure_files(f);
}

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Put runs of one scenario side by side (lab and simulated, native and FIL, two "
      "algorithms): metric differences, aligned events, the Fig. 7/8 panels overlaid "
      "(docs/lab.md)");
  cmd->add_option("runs", args->runs,
                  "Two or more run directories (run, fil, demo, record); the first is the "
                  "reference the differences are taken from")
      ->required()
      ->expected(2, -1);
  cmd->add_option("--scenario", args->scenario,
                  "The scenario file the runs were made from, for the panels' geometry (robot "
                  "and person radii); default: the platform's defaults")
      ->check(kNonEmpty);
  cmd->add_option("--out", args->out, "Output directory (default: out/compare)")->check(kNonEmpty);
  cmd->add_flag("--force-different", args->force_different,
                "Compare runs of different scenarios (refused otherwise); the people must "
                "still be as many");
  cmd->callback([args] { compare(*args); });
}

const CommandRegistration kRegistration{27, add_compare_command};

}  // namespace
}  // namespace hribench::cli
