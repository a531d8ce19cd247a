#include "run_view.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace hribench::repro::detail {

TraceView::TraceView(const FigureRun& run, size_t num_humans) {
  hx_m.resize(num_humans);
  hy_m.resize(num_humans);
  reading_m.resize(controller::kNumSensors);
  for (const core::TraceRow& r : run.trace) {
    if (r.people_m.size() != num_humans) {
      throw std::invalid_argument(fmt::format("the trace has {} person(s) but the scenario {}",
                                              r.people_m.size(), num_humans));
    }
    t_s.push_back(core::printed_t_s(r.t_us));
    x_m.push_back(r.position_m.x());
    y_m.push_back(r.position_m.y());
    heading_rad.push_back(r.heading_rad);
    clearance_m.push_back(r.clearance_m);
    arm_clearance_m.push_back(r.arm_clearance_m);
    arm.push_back(r.arm_reacting ? 1 : 0);
    const bool moving =
        std::any_of(r.drive.begin(), r.drive.end(), [](int8_t d) { return d != 0; });
    driven.push_back(moving ? 1 : 0);
    for (size_t k = 0; k < num_humans; ++k) {
      hx_m[k].push_back(r.people_m[k].x());
      hy_m[k].push_back(r.people_m[k].y());
    }
    for (int k = 0; k < controller::kNumSensors; ++k) reading_m[k].push_back(r.reading_m[k]);
  }
}

size_t TraceView::row_after(double t) const {
  const auto it = std::lower_bound(t_s.begin(), t_s.end(), t - 1e-9);
  return it == t_s.end() ? t_s.size() - 1 : static_cast<size_t>(it - t_s.begin());
}

size_t TraceView::row_at(double t) const {
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), t + 1e-9);
  return it == t_s.begin() ? 0 : static_cast<size_t>(it - t_s.begin()) - 1;
}

sim::Vec2 TraceView::direction(const std::vector<double>& xs, const std::vector<double>& ys,
                               size_t i) const {
  const size_t a = row_at(t_s[i] - 0.3), b = row_at(t_s[i] + 0.3);
  const sim::Vec2 d{xs[b] - xs[a], ys[b] - ys[a]};
  return d.norm() > 1e-3 ? sim::Vec2(d / d.norm()) : sim::Vec2{0.0, 0.0};
}

void Box2::add(double x, double y, double r) {
  x0 = std::min(x0, x - r);
  x1 = std::max(x1, x + r);
  y0 = std::min(y0, y - r);
  y1 = std::max(y1, y + r);
}

void Box2::add(const Box2& b) {
  add(b.x0, b.y0, 0.0);
  add(b.x1, b.y1, 0.0);
}

Box2 Box2::padded(double pad_m) const {
  Box2 b;
  b.x0 = std::floor((x0 - pad_m) * 10.0) / 10.0;
  b.x1 = std::ceil((x1 + pad_m) * 10.0) / 10.0;
  b.y0 = std::floor((y0 - pad_m) * 10.0) / 10.0;
  b.y1 = std::ceil((y1 + pad_m) * 10.0) / 10.0;
  return b;
}

std::vector<Circle> safe_circles(const TraceView& v, const FigureRun& run) {
  std::vector<std::pair<double, std::string>> instants = {{0.0, "start"}};
  if (run.first_reaction_us) {
    const double t = static_cast<double>(*run.first_reaction_us) * 1e-6;
    instants.emplace_back(t, fmt::format("first reaction {:.1f} s", t));
  }
  // the closest approach among the known clearances (a recorded run without a track knows
  // none: NaN)
  size_t closest = v.rows();
  for (size_t i = 0; i < v.rows(); ++i) {
    if (std::isnan(v.clearance_m[i])) continue;
    if (closest == v.rows() || v.clearance_m[i] < v.clearance_m[closest]) closest = i;
  }
  if (closest < v.rows()) {
    instants.emplace_back(v.t_s[closest], fmt::format("closest {:.1f} s", v.t_s[closest]));
  }
  std::vector<Circle> drawn;
  for (const auto& [t, label] : instants) {
    const size_t i = v.row_at(t);
    auto same = std::find_if(drawn.begin(), drawn.end(), [&](const Circle& c) {
      return std::hypot(v.x_m[i] - c.x_m, v.y_m[i] - c.y_m) < 0.1;
    });
    if (same != drawn.end()) {
      same->label += " / " + label;
    } else {
      drawn.push_back({t, v.x_m[i], v.y_m[i], label});
    }
  }
  return drawn;
}

Box2 path_box(const core::Scenario& scenario, const TraceView& v, const FigureRun& run) {
  Box2 b;
  const double base = scenario.platform.base_radius_m;
  for (size_t i = 0; i < v.rows(); ++i) {
    b.add(v.x_m[i], v.y_m[i], base);
    for (size_t k = 0; k < v.hx_m.size(); ++k) {
      b.add(v.hx_m[k][i], v.hy_m[k][i], scenario.humans[k].radius_m);
    }
  }
  // the safe circles and room for their labels
  for (const Circle& c : safe_circles(v, run)) {
    b.add(c.x_m, c.y_m, base + run.safe_distance_m);
    b.add(c.x_m, c.y_m, base + run.safe_distance_m + 2.5 * kCircleLabelM);
  }
  return b;
}

}  // namespace hribench::repro::detail
