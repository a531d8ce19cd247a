// The paper's evaluation end to end (section III): both experiments under both algorithms
// with the Fig. 7 / Fig. 8 panels, one side-by-side figure per scenario, and a summary
// table of the safety metrics of every run.
#ifndef HRIBENCH_REPRO_DEMO_H_
#define HRIBENCH_REPRO_DEMO_H_

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hribench/core/scenario.h"
#include "hribench/core/world_driver.h"
#include "hribench/plot/gnuplot.h"
#include "hribench/repro/coverage.h"
#include "hribench/repro/drive.h"
#include "hribench/repro/figure_data.h"
#include "hribench/repro/panels.h"
#include "hribench/repro/theory.h"

namespace hribench::repro {

/// One run of the demo.
struct DemoRun {
  std::filesystem::path dir;               ///< OUT/<scenario>-<algorithm>.
  core::RunOutput output;                  ///< The run itself.
  std::vector<plot::FigureFiles> figures;  ///< paths, clearance, reaction.
};

/// What the demo wrote.
struct DemoResult {
  std::vector<DemoRun> runs;                   ///< Scenario-major, then algorithm.
  std::vector<plot::FigureFiles> comparisons;  ///< OUT/<scenario>-compare, one per scenario.
  std::filesystem::path summary_md;            ///< OUT/summary.md.
  std::string summary_table;                   ///< The Markdown table of summary.md.
  TheoryReport theory;                         ///< OUT/theory: head-on runs beside the model.
  std::vector<Table3Result> table3;            ///< OUT/table3: Table III in simulation (-N).
  plot::FigureFiles table3_figure;             ///< OUT/table3/table3.
  CoverageRing coverage;                       ///< OUT/coverage: the ring at the safe distance.
  plot::FigureFiles coverage_figure;           ///< OUT/coverage/coverage.
  /// The pages DemoPageWriter wrote (the replay pages), as it returned them.
  std::vector<std::filesystem::path> pages;
};

/// Writes pages about the demo's runs and returns their paths (under OUT). `hribench demo`
/// writes the replay pages of bench/view through it, which repro does not depend on.
using DemoPageWriter = std::function<std::vector<std::filesystem::path>(const DemoResult&)>;

/// Runs every scenario under every algorithm in `algorithms`, writes each run directory
/// (trace.csv, summary.json, events.csv, figure data, panels a-c), one comparison figure
/// per scenario, Table III in simulation under OUT/table3, the sensor coverage of the
/// first scenario's robot under OUT/coverage, the theory comparison under OUT/theory
/// (docs/theory.md) and OUT/summary.md. `write_pages`, when given, is called after every
/// run and figure and before summary.md, which links each page it returns.
/// Figures need gnuplot; without it, their scripts and data are still written and
/// FigureFiles::problem says so.
DemoResult run_demo(const std::vector<core::Scenario>& scenarios,
                    const std::vector<controller::AlgorithmId>& algorithms,
                    const std::filesystem::path& out_dir, const RunFigureOptions& options = {},
                    const DemoPageWriter& write_pages = {});

/// The Markdown table of the safety metrics, one row per run.
std::string summary_table_markdown(const std::vector<DemoRun>& runs);

}  // namespace hribench::repro

#endif  // HRIBENCH_REPRO_DEMO_H_
