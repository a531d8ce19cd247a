// Figures of runs in the style of the paper's Fig. 7 and Fig. 8: (a) the paths of robot and
// person in x-y with numbered step markers, (b) clearance over time, (c) arm reaction and
// base motion over time; and one figure that puts several runs of a scenario side by side.
#ifndef HRIBENCH_BENCH_FIGURES_H_
#define HRIBENCH_BENCH_FIGURES_H_

#include <filesystem>
#include <string>
#include <vector>

#include "hribench/bench/gnuplot.h"
#include "hribench/bench/runner.h"
#include "hribench/bench/scenario.h"

namespace hribench::bench {

/// Options of the run figures.
struct RunFigureOptions {
  /// Period of the numbered markers on the paths, s. The paper numbers "steps" without a
  /// time scale; scenarios/paper-s1.yaml and paper-s2.yaml take them as 1 s apart.
  double step_s = 1.0;
};

/// Writes DIR/steps.csv (step markers) and DIR/motion.csv (arm reaction, base drive and
/// speed over time) beside DIR/trace.csv (write_run_dir writes that), then draws
/// DIR/paths (panel a), DIR/clearance (panel b) and DIR/reaction (panel c).
std::vector<FigureFiles> draw_run_figures(const std::filesystem::path& run_dir,
                                          const Scenario& scenario, const RunOutput& run,
                                          const RunFigureOptions& options = {});

/// Draws STEM with one column per run (same scenario, e.g. both algorithms) and the three
/// panels as rows, on shared axes. `run_dirs[i]` holds run i's trace.csv, steps.csv and
/// motion.csv (draw_run_figures writes them) and is given relative to STEM's folder.
FigureFiles draw_comparison_figure(const std::filesystem::path& stem, const Scenario& scenario,
                                   const std::vector<RunOutput>& runs,
                                   const std::vector<std::string>& run_dirs,
                                   const RunFigureOptions& options = {});

}  // namespace hribench::bench

#endif  // HRIBENCH_BENCH_FIGURES_H_
