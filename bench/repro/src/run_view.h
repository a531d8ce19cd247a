// Private to the figures (figure_data.cpp, panels.cpp): a run's trace as columns, and the
// geometry that both the figure data and the panels derive from it.
#ifndef HRIBENCH_REPRO_SRC_RUN_VIEW_H_
#define HRIBENCH_REPRO_SRC_RUN_VIEW_H_

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hribench/core/scenario.h"
#include "hribench/repro/figure_data.h"
#include "hribench/sim/geometry.h"

namespace hribench::repro::detail {

/// Gap between a safe circle and its label, m.
inline constexpr double kCircleLabelM = 0.06;

/// The columns of a run's trace that the figures use.
struct TraceView {
  std::vector<double> t_s, x_m, y_m, heading_rad, clearance_m, arm_clearance_m;
  std::vector<int> arm, driven;
  std::vector<std::vector<double>> hx_m, hy_m;                // [person][row]
  std::vector<std::vector<std::optional<double>>> reading_m;  // [sensor][row]

  /// The trace of `run`; throws std::invalid_argument unless its people are the
  /// scenario's `num_humans`.
  TraceView(const FigureRun& run, size_t num_humans);

  size_t rows() const { return t_s.size(); }
  /// The first row at or after t (the last row when t is past the end).
  size_t row_after(double t) const;
  /// The last row at or before t.
  size_t row_at(double t) const;
  /// Unit direction of travel of a path around row i (over +-0.3 s); zero when at rest.
  sim::Vec2 direction(const std::vector<double>& xs, const std::vector<double>& ys, size_t i) const;
};

/// Axis ranges of a paths panel, m.
struct Box2 {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  void add(double x, double y, double r);
  void add(const Box2& b);
  /// Rounded out to 0.1 m with a margin.
  Box2 padded(double pad_m) const;
};

/// The robot at one instant, for the safe circle.
struct Circle {
  double t_s, x_m, y_m;
  std::string label;
};

/// The robot at a few instants, for the safe circle: the start, the first reaction and the
/// closest approach. Instants where the robot has not moved share a circle and its label.
std::vector<Circle> safe_circles(const TraceView& v, const FigureRun& run);

/// What a paths panel must show: every body with its radius, the safe circles and room
/// for their labels.
Box2 path_box(const core::Scenario& scenario, const TraceView& v, const FigureRun& run);

}  // namespace hribench::repro::detail

#endif  // HRIBENCH_REPRO_SRC_RUN_VIEW_H_
