// The panels of a run in the style of the paper's Fig. 7 and Fig. 8: (a) the paths of robot
// and people in x-y with numbered step markers, (b) clearance over time, (c) arm reaction
// and base motion over time; and one figure that puts several runs of a scenario side by
// side. The scripts read the run's trace.csv and its figure data (figure_data.h).
#ifndef HRIBENCH_REPRO_PANELS_H_
#define HRIBENCH_REPRO_PANELS_H_

#include <filesystem>
#include <string>
#include <vector>

#include "hribench/core/scenario.h"
#include "hribench/plot/gnuplot.h"
#include "hribench/repro/figure_data.h"

namespace hribench::repro {

/// Writes the figure data (write_run_figure_data) and draws DIR/paths (panel a),
/// DIR/clearance (panel b) and DIR/reaction (panel c), which read DIR/trace.csv: call
/// write_run_dir first. Returns the three figures in that order.
std::vector<plot::FigureFiles> draw_run_figures(const std::filesystem::path& dir,
                                                const core::Scenario& scenario,
                                                const FigureRun& run,
                                                const RunFigureOptions& options = {});

/// Draws STEM with one column per run (the same scenario under different algorithms) and
/// the three panels as rows, on shared axes. `run_dirs[i]` holds run i's trace.csv and
/// figure data (draw_run_figures writes them) and is given relative to STEM's folder.
plot::FigureFiles draw_comparison_figure(const std::filesystem::path& stem,
                                         const core::Scenario& scenario,
                                         const std::vector<FigureRun>& runs,
                                         const std::vector<std::string>& run_dirs,
                                         const RunFigureOptions& options = {});

}  // namespace hribench::repro

#endif  // HRIBENCH_REPRO_PANELS_H_
