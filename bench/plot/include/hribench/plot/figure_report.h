// What a command tells its user about the figures it drew: where the image is, or, when
// gnuplot did not draw it, where its script is and why.
#ifndef HRIBENCH_PLOT_FIGURE_REPORT_H_
#define HRIBENCH_PLOT_FIGURE_REPORT_H_

#include <string>

#include "hribench/plot/gnuplot.h"

namespace hribench::plot {

/// "PNG (+ .svg, .gpALSO)" for a drawn figure, else "SCRIPT and its data (no image)".
/// `also` names extra files kept beside it, as ", a.csv".
std::string figure_files_line(const FigureFiles& figure, const std::string& also = "");

/// The short form of a listing of many figures: "PNG (+ .svg, .gp)" for a drawn figure,
/// else "SCRIPT (script and data, no image)".
std::string figure_listing_line(const FigureFiles& figure);

/// Prints "  " + figure_files_line on stdout and, when the figure was not drawn,
/// "hribench: WHY" (FigureFiles::problem) on stderr.
void print_figure_files(const FigureFiles& figure, const std::string& also = "");

}  // namespace hribench::plot

#endif  // HRIBENCH_PLOT_FIGURE_REPORT_H_
