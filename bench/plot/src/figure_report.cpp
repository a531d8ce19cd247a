#include "hribench/plot/figure_report.h"

#include <cstdio>

#include <fmt/format.h>

namespace hribench::plot {

std::string figure_files_line(const FigureFiles& figure, const std::string& also) {
  if (figure.drawn) return fmt::format("{} (+ .svg, .gp{})", figure.png.string(), also);
  return fmt::format("{} and its data (no image)", figure.script.string());
}

std::string figure_listing_line(const FigureFiles& figure) {
  if (figure.drawn) return fmt::format("{} (+ .svg, .gp)", figure.png.string());
  return fmt::format("{} (script and data, no image)", figure.script.string());
}

void print_figure_files(const FigureFiles& figure, const std::string& also) {
  fmt::print("  {}\n", figure_files_line(figure, also));
  if (!figure.drawn) fmt::print(stderr, "hribench: {}\n", figure.problem);
}

}  // namespace hribench::plot
