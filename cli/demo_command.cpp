// hribench demo [--out DIR] [--scenarios DIR]: the paper's two experiments under both
// algorithms, with the Fig. 7 / Fig. 8 panels per run, a side-by-side figure per scenario
// and DIR/summary.md.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/controller/algorithms.h"
#include "hribench/plot/figure_report.h"
#include "hribench/plot/gnuplot.h"
#include "hribench/repro/demo.h"
#include "hribench/view/replay.h"

namespace hribench::cli {
namespace {

constexpr const char* kPaperScenarios[] = {"paper-s1.yaml", "paper-s2.yaml"};

struct DemoArgs {
  std::string out = "out/demo";
  std::string scenarios;
};

// The built-in scenario folder: ./scenarios, else the one beside the build folder that
// holds this executable (build/hribench -> scenarios/).
std::filesystem::path find_scenarios_dir(const std::string& given) {
  if (!given.empty()) return given;
  if (std::filesystem::exists("scenarios/paper-s1.yaml")) return "scenarios";
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = exe.parent_path().parent_path() / "scenarios";
    if (std::filesystem::exists(beside / "paper-s1.yaml")) return beside;
  }
  throw CommandError(kBadInput,
                     "cannot find the paper's scenarios (scenarios/paper-s1.yaml): run from the "
                     "project folder or pass --scenarios DIR");
}

void print_figures(const std::vector<plot::FigureFiles>& figures, const std::string& indent) {
  for (const plot::FigureFiles& f : figures) {
    fmt::print("{}{}\n", indent, plot::figure_listing_line(f));
  }
}

void demo(const DemoArgs& args) {
  const std::filesystem::path dir = find_scenarios_dir(args.scenarios);
  std::vector<core::Scenario> scenarios;
  for (const char* file : kPaperScenarios) {
    scenarios.push_back(load_scenario((dir / file).string(), {}));
  }
  // the paper's two: the demo reproduces the paper's runs and figures (the paper scenarios
  // set the paper algorithms' robot.safe_distance_m, which e.g. ssm does not declare); the
  // league (docs/league.md) compares every algorithm
  const std::vector<controller::AlgorithmId> algorithms = {controller::AlgorithmId::kArmFirst,
                                                           controller::AlgorithmId::kBaseFirst};
  const bool gnuplot = plot::gnuplot_available();
  // the replay pages: one per run, and one per scenario playing its algorithms side by side
  // (here and not in repro, which does not depend on view); summary.md links them
  const auto write_replays = [&](const repro::DemoResult& demo) {
    std::vector<std::filesystem::path> pages;
    for (size_t s = 0; s < scenarios.size(); ++s) {
      std::vector<std::filesystem::path> dirs;
      for (size_t a = 0; a < algorithms.size(); ++a) {
        const repro::DemoRun& run = demo.runs[s * algorithms.size() + a];
        pages.push_back(view::write_run_replay(run.dir, scenarios[s]));
        dirs.push_back(run.dir);
      }
      pages.push_back(std::filesystem::path(args.out) / (scenarios[s].name + "-compare.html"));
      view::write_comparison_replay(pages.back(), dirs, scenarios[s]);
    }
    return pages;
  };
  const repro::DemoResult result =
      repro::run_demo(scenarios, algorithms, args.out, {}, write_replays);

  fmt::print("{}\n", result.summary_table);
  fmt::print("Wrote, under {}:\n", args.out);
  for (const repro::DemoRun& r : result.runs) {
    fmt::print("  {}/: trace.csv, summary.json, events.csv, missed_pings.csv, figure data\n",
               r.dir.string());
    print_figures(r.figures, "    ");
  }
  print_figures(result.comparisons, "  ");
  for (const std::filesystem::path& page : result.pages) {
    fmt::print("  {}: replay, open it in a browser\n", page.string());
  }
  double worst_cm = 0.0;
  for (const auto& r : result.table3) worst_cm = std::max(worst_cm, std::abs(r.diff_cm));
  const std::filesystem::path out = args.out;
  fmt::print("  {}: Table III in simulation, largest |sim - paper| {:.2f} cm\n",
             (out / "table3" / "table3.csv").string(), worst_cm);
  print_figures({result.table3_figure}, "    ");
  fmt::print("  {}: a person at the safe distance is seen at {:.1f} % of bearings\n",
             (out / "coverage" / "coverage.json").string(),
             100.0 * result.coverage.covered_fraction);
  print_figures({result.coverage_figure}, "    ");
  fmt::print("  {}: {} of {} head-on runs inside the model's band\n",
             (out / "theory" / "theory.csv").string(), result.theory.agreeing,
             result.theory.rows.size());
  print_figures({result.theory.figure}, "    ");
  fmt::print("  {}: the table above, and where each figure is\n", result.summary_md.string());
  if (!gnuplot) {
    fmt::print(stderr,
               "hribench: gnuplot is not installed (Debian: apt-get install gnuplot-nox): wrote "
               "the data and the .gp scripts, but no PNG or SVG\n");
  }
}

void add_demo_command(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Reproduce the paper's Fig. 7 and Fig. 8: both paper scenarios under both algorithms, "
      "figures per run and per scenario, DIR/summary.md");
  cmd->add_option("--out", args->out, "Output directory")->capture_default_str();
  cmd->add_option("--scenarios", args->scenarios,
                  "Folder holding paper-s1.yaml and paper-s2.yaml (default: ./scenarios, or the "
                  "one beside the build folder)");
  cmd->callback([args] { demo(*args); });
}

const CommandRegistration kRegistration{20, add_demo_command};

}  // namespace
}  // namespace hribench::cli
