// Private to compare.cpp: the Fig. 7/8 panels with several runs overlaid on one set of axes.
#ifndef HRIBENCH_REPRO_SRC_COMPARE_PANELS_H_
#define HRIBENCH_REPRO_SRC_COMPARE_PANELS_H_

#include <filesystem>
#include <vector>

#include "hribench/core/scenario.h"
#include "hribench/plot/gnuplot.h"
#include "hribench/repro/compare.h"

namespace hribench::repro::detail {

/// Writes OUT/LABEL/trace.csv (a copy of the run's) and OUT/LABEL/ figure data for every
/// run, then draws OUT/paths, OUT/clearance and OUT/reaction with every run overlaid, each
/// run in its own colour. Returns the three figures in that order.
std::vector<plot::FigureFiles> draw_overlaid_panels(const std::filesystem::path& out,
                                                    const core::Scenario& scenario,
                                                    const std::vector<CompareRun>& runs,
                                                    const RunFigureOptions& options);

}  // namespace hribench::repro::detail

#endif  // HRIBENCH_REPRO_SRC_COMPARE_PANELS_H_
