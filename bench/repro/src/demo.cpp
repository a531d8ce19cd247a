#include "hribench/repro/demo.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "hribench/core/run_dir.h"
#include "hribench/core/runner.h"
#include "hribench/io/files.h"

namespace hribench::repro {
namespace {

std::string seconds(const std::optional<double>& s) {
  return s ? fmt::format("{:.2f}", *s) : "–";
}

}  // namespace

std::string summary_table_markdown(const std::vector<DemoRun>& runs) {
  std::string out =
      "| scenario | algorithm | min clearance (m) | min arm clearance (m) | contacts | "
      "contact time (s) | time unsafe (s) | of it at rest (s) | intrusions | unanswered | "
      "mean / max latency (s) | arm reactions | base moves | base travel (m) | pings | "
      "missed pings |\n"
      "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const DemoRun& r : runs) {
    const core::Summary& s = r.output.summary;
    out += fmt::format(
        "| {} | {} | {:.3f} | {:.3f} | {} | {:.2f} | {:.2f} | {:.2f} | {} | {} | {} / {} | {} | "
        "{} | {:.2f} | {} | {} |\n",
        r.output.scenario, r.output.algorithm, s.min_clearance_m, s.min_arm_clearance_m, s.contacts,
        s.contact_time_s, s.time_unsafe_s, s.time_unsafe_at_rest_s, s.intrusions,
        s.unanswered_intrusions, seconds(s.reaction_latency_s), seconds(s.max_reaction_latency_s),
        s.arm_reactions, s.base_moves, s.base_travel_m, s.pings, s.missed_pings);
  }
  return out;
}

DemoResult run_demo(const std::vector<core::Scenario>& scenarios,
                    const std::vector<controller::AlgorithmId>& algorithms,
                    const std::filesystem::path& out_dir, const RunFigureOptions& options,
                    const DemoPageWriter& write_pages) {
  DemoResult result;
  std::filesystem::create_directories(out_dir);
  for (const core::Scenario& base : scenarios) {
    std::vector<FigureRun> figure_runs;
    std::vector<std::string> dirs;
    for (controller::AlgorithmId id : algorithms) {
      core::Scenario s = base;
      s.robot.algorithm = id;
      DemoRun run;
      const std::string name = fmt::format("{}-{}", s.name, controller::algorithm_name(id));
      run.dir = out_dir / name;
      run.output = core::run_native(s, true);
      core::write_run_dir(run.dir, run.output);
      figure_runs.push_back(figure_run(run.output));
      run.figures = draw_run_figures(run.dir, s, figure_runs.back(), options);
      dirs.push_back(name);
      result.runs.push_back(std::move(run));
    }
    result.comparisons.push_back(draw_comparison_figure(out_dir / (base.name + "-compare"), base,
                                                        figure_runs, dirs, options));
  }

  // the paper's section III-A: Table III repeated on the simulated base
  const core::Scenario robot = scenarios.empty() ? core::Scenario{} : scenarios.front();
  const std::filesystem::path t3 = out_dir / "table3";
  std::filesystem::create_directories(t3);
  result.table3 = reproduce_table3(robot.platform, controller::Primitive::kMinusN);
  io::write_file_atomic(t3 / "table3.csv", table3_csv(result.table3));
  result.table3_figure = draw_table3_figure(t3 / "table3", "table3.csv", robot.platform,
                                            controller::Primitive::kMinusN);

  // where the sensors see a person at the safe distance (docs/coverage.md)
  SensorCoverage cov(robot.platform, robot.sensors, 0.2);
  result.coverage = cov.ring(robot.param("safe_distance_mm").value_or(500) / 1000.0);
  std::filesystem::create_directories(out_dir / "coverage");
  io::write_file_atomic(out_dir / "coverage" / "coverage.json",
                        coverage_json(cov, result.coverage).dump(2) + "\n");
  result.coverage_figure =
      draw_coverage_figure(out_dir / "coverage" / "coverage", cov, result.coverage);

  // the paper says its results were close to theory: head-on approaches beside the model
  result.theory = write_theory_comparison(out_dir / "theory", robot);

  if (write_pages) result.pages = write_pages(result);

  // summary.md: the table, then where each figure and page is
  result.summary_table = summary_table_markdown(result.runs);
  std::string md =
      "# hribench demo: the paper's two experiments under both algorithms\n\n"
      "Scenarios from the paper's section III-B (Fig. 7: scenario 1, Fig. 8: scenario 2), "
      "run in the simulator. Distances in m, times in s; clearance is rim to body surface. "
      "docs/metrics.md defines every column.\n\n" +
      result.summary_table;
  double worst_cm = 0.0;
  for (const Table3Result& r : result.table3) worst_cm = std::max(worst_cm, std::abs(r.diff_cm));
  md += fmt::format(
      "\n## The paper beside the bench\n\n"
      "- Table III (section III-A) driven on the simulated base: largest difference "
      "{:.2f} cm over the 12 rows (`table3/table3.csv`, `table3/table3.png`).\n"
      "- Sensor coverage of a person of radius 0.2 m at the safe distance: seen at {:.1f} % "
      "of bearings, largest blind gap {:.1f}° (`coverage/`; docs/coverage.md explains the "
      "paper's missed detections in scenario 1, steps 15-16).\n"
      "- Head-on approach, model against simulation: {} of {} runs inside the predicted "
      "band (`theory/`; docs/theory.md).\n",
      worst_cm, 100.0 * result.coverage.covered_fraction, result.coverage.largest_gap_deg,
      result.theory.agreeing, result.theory.rows.size());
  md += "\n## Figures\n\n";
  for (const DemoRun& r : result.runs) {
    md += fmt::format("- `{0}/`: `paths.png` (a), `clearance.png` (b), `reaction.png` (c)\n",
                      r.dir.filename().string());
  }
  for (const plot::FigureFiles& f : result.comparisons) {
    md += fmt::format("- `{}`: both algorithms side by side\n", f.png.filename().string());
  }
  md +=
      "- `table3/table3.png`: Table III, paper and simulation\n"
      "- `coverage/coverage.png`: where the six sensors see a person\n"
      "- `theory/theory.png`: a person walking straight at the robot, simulated and predicted\n";
  md +=
      "\nEach figure has its gnuplot script (`.gp`) and data beside it; "
      "`gnuplot NAME.gp` in its folder redraws it.\n";
  if (!result.pages.empty()) {
    md +=
        "\n## Replay pages\n\n"
        "Open them in a browser: a run's `replay.html` plays that run back, "
        "`SCENARIO-compare.html` plays both algorithms side by side.\n\n";
    for (const std::filesystem::path& page : result.pages) {
      const std::string link = std::filesystem::proximate(page, out_dir).generic_string();
      md += fmt::format("- [{0}]({0})\n", link);
    }
  }
  result.summary_md = out_dir / "summary.md";
  io::write_file_atomic(result.summary_md, md);
  return result;
}

}  // namespace hribench::repro
