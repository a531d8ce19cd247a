#include "hribench/plot/style.h"

#include <fmt/format.h>

namespace hribench::plot::style {

std::string screen_margins(double left, double right, double bottom, double top) {
  return fmt::format(
      "set lmargin at screen {:.4f}; set rmargin at screen {:.4f}; "
      "set bmargin at screen {:.4f}; set tmargin at screen {:.4f}\n",
      left, right, bottom, top);
}

}  // namespace hribench::plot::style
