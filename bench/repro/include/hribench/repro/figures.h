// Figures of runs in the style of the paper's Fig. 7 and Fig. 8: (a) the paths of robot and
// people in x-y with numbered step markers, (b) clearance over time, (c) arm reaction and
// base motion over time; and one figure that puts several runs of a scenario side by side.
#ifndef HRIBENCH_REPRO_FIGURES_H_
#define HRIBENCH_REPRO_FIGURES_H_

#include <filesystem>
#include <string>
#include <vector>

#include "hribench/core/scenario.h"
#include "hribench/core/world_driver.h"
#include "hribench/plot/gnuplot.h"

namespace hribench::repro {

/// Options of the run figures.
struct RunFigureOptions {
  /// Period of the numbered markers on the paths, s; default 1. The paper numbers "steps"
  /// without a time scale; scenarios/paper-s1.yaml and paper-s2.yaml take them as 1 s
  /// apart, step 1 at t = 0.
  double step_s = 1.0;
  /// Number of instants, spread over the run, at which the safe-distance circle is drawn
  /// around the robot (besides the first reaction, which always gets one); default 2.
  int circle_instants = 2;
};

/// The data files of one run's figures, written beside its trace.csv.
struct RunFigureData {
  std::filesystem::path steps;     ///< steps.csv: numbered markers of every body.
  std::filesystem::path motion;    ///< motion.csv: arm reaction, base drive and speed over time.
  std::filesystem::path circles;   ///< circles.csv: robot disc and safe circle at a few instants.
  std::filesystem::path cones;     ///< cones.csv: sensor cones at the first reaction.
  double first_reaction_s = -1.0;  ///< Time of the first actuator command, s; < 0: none.
};

/// Writes DIR/steps.csv, DIR/motion.csv, DIR/circles.csv and DIR/cones.csv from a traced
/// run (throws std::invalid_argument when the run was not traced).
RunFigureData write_run_figure_data(const std::filesystem::path& run_dir,
                                    const core::Scenario& scenario, const core::RunOutput& run,
                                    const RunFigureOptions& options = {});

/// Writes the figure data (write_run_figure_data) and draws DIR/paths (panel a),
/// DIR/clearance (panel b) and DIR/reaction (panel c), which read DIR/trace.csv: call
/// write_run_dir first. Returns the three figures in that order.
std::vector<plot::FigureFiles> draw_run_figures(const std::filesystem::path& run_dir,
                                                const core::Scenario& scenario,
                                                const core::RunOutput& run,
                                                const RunFigureOptions& options = {});

/// Draws STEM with one column per run (the same scenario under different algorithms) and
/// the three panels as rows, on shared axes. `run_dirs[i]` holds run i's trace.csv and
/// figure data (draw_run_figures writes them) and is given relative to STEM's folder.
plot::FigureFiles draw_comparison_figure(const std::filesystem::path& stem,
                                         const core::Scenario& scenario,
                                         const std::vector<core::RunOutput>& runs,
                                         const std::vector<std::string>& run_dirs,
                                         const RunFigureOptions& options = {});

}  // namespace hribench::repro

#endif  // HRIBENCH_REPRO_FIGURES_H_
