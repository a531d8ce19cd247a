// Ranges as text and the message of a value outside one (core/strict_yaml.h).
#include <cmath>

#include <fmt/format.h>

#include "hribench/core/strict_yaml.h"

namespace hribench::core {
namespace {

std::string end_text(double v) {
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  return format_number(v);
}

}  // namespace

std::string range_text(const Range& range) {
  return fmt::format("{}{}, {}{}", range.lo_open ? '(' : '[', end_text(range.lo),
                     end_text(range.hi), range.hi_open ? ')' : ']');
}

std::string out_of_range(std::string_view name, double x, std::string_view got,
                         const Range& range) {
  if (range.contains(x)) return {};
  // the violated end (a NaN is said to violate the lower one)
  const bool high = x > range.hi || (range.hi_open && x == range.hi);
  std::string text = !high ? fmt::format("{} must be {} {}, got {}", name,
                                         range.lo_open ? ">" : ">=", end_text(range.lo), got)
                           : fmt::format("{} must be {} {}, got {}", name,
                                         range.hi_open ? "<" : "<=", end_text(range.hi), got);
  if (range.why != nullptr) {
    const std::string unit =
        range.unit != nullptr && *range.unit ? fmt::format(" {}", range.unit) : "";
    text += fmt::format(" (valid: {}{}: {})", range_text(range), unit, range.why);
  }
  return text;
}

}  // namespace hribench::core
