// The report's figures (private to the sweep library).
#ifndef HRIBENCH_SWEEP_REPORT_FIGURES_H_
#define HRIBENCH_SWEEP_REPORT_FIGURES_H_

#include <filesystem>
#include <vector>

#include "hribench/sweep/report_markdown.h"
#include "hribench/sweep/spec.h"
#include "metric_table.h"

namespace hribench::sweep {

/// Draws each key metric (contact rate, minimum clearance, time unsafe) against each
/// varied parameter into DIR/figures/ (NAME.gp, NAME.dat, PNG, SVG), one line per
/// algorithm with 95% error bars; a parameter that cannot be an axis (one value, a zero
/// width range, a disc) is listed as not plotted. Returns the list, in vary order.
std::vector<ReportFigure> draw_sweep_figures(const std::filesystem::path& dir, const Sweep& sweep,
                                             const MetricTable& t);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_REPORT_FIGURES_H_
