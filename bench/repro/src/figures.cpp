#include "hribench/repro/figures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "hribench/core/csv.h"
#include "hribench/io/files.h"

namespace hribench::repro {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// markers closer than this to the previous one share its label ("5–10" for a wait)
constexpr double kSameSpotM = 0.03;
// gap between a safe circle and its label, m
constexpr double kCircleLabelM = 0.06;

constexpr const char* kRobotColour = "#1f77b4";
constexpr const char* kPersonColours[] = {"#d62728", "#9467bd", "#8c564b", "#e377c2"};
constexpr const char* kSafeColour = "#2ca02c";
constexpr const char* kConeColour = "#ff7f0e";

const char* person_colour(size_t k) {
  return kPersonColours[k % std::size(kPersonColours)];
}

// The columns of trace.csv the figures use, parsed once.
struct TraceView {
  std::vector<double> t_s, x_m, y_m, heading_rad, clearance_m, arm_clearance_m;
  std::vector<int> arm, driven;
  std::vector<std::vector<double>> hx_m, hy_m;                // [person][row]
  std::vector<std::vector<std::optional<double>>> reading_m;  // [sensor][row]

  size_t rows() const { return t_s.size(); }
  // the first row at or after t_s (the last row when t_s is past the end)
  size_t row_after(double t) const {
    const auto it = std::lower_bound(t_s.begin(), t_s.end(), t - 1e-9);
    return it == t_s.end() ? t_s.size() - 1 : static_cast<size_t>(it - t_s.begin());
  }
  // unit direction of travel of a path around row i (over +-0.3 s); zero when at rest
  sim::Vec2 direction(const std::vector<double>& xs, const std::vector<double>& ys,
                      size_t i) const {
    const size_t a = row_at(t_s[i] - 0.3), b = row_at(t_s[i] + 0.3);
    const sim::Vec2 d{xs[b] - xs[a], ys[b] - ys[a]};
    return d.norm() > 1e-3 ? sim::Vec2(d / d.norm()) : sim::Vec2{0.0, 0.0};
  }
  // the last row at or before t_s
  size_t row_at(double t) const {
    const auto it = std::upper_bound(t_s.begin(), t_s.end(), t + 1e-9);
    return it == t_s.begin() ? 0 : static_cast<size_t>(it - t_s.begin()) - 1;
  }
};

TraceView parse_trace(const core::RunOutput& run, size_t num_humans) {
  if (run.trace_csv.empty()) {
    throw std::invalid_argument("run figures need a traced run (core::run_native(scenario, true))");
  }
  const core::CsvTable t = core::parse_csv(run.trace_csv, "trace.csv");
  TraceView v;
  const size_t c_t = t.require("t_s"), c_x = t.require("robot_x_m"), c_y = t.require("robot_y_m"),
               c_h = t.require("robot_heading_rad"), c_c = t.require("clearance_m"),
               c_ac = t.require("arm_clearance_m"), c_arm = t.require("arm_reacting");
  size_t c_w[controller::kNumWheels], c_s[controller::kNumSensors];
  for (int i = 0; i < controller::kNumWheels; ++i)
    c_w[i] = t.require(fmt::format("wheel{}", i + 1));
  for (int k = 0; k < controller::kNumSensors; ++k) c_s[k] = t.require(fmt::format("s{}_m", k + 1));
  std::vector<size_t> c_hx, c_hy;
  for (size_t k = 1; k <= num_humans; ++k) {
    c_hx.push_back(t.require(fmt::format("h{}_x_m", k)));
    c_hy.push_back(t.require(fmt::format("h{}_y_m", k)));
  }
  v.hx_m.resize(num_humans);
  v.hy_m.resize(num_humans);
  v.reading_m.resize(controller::kNumSensors);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    v.t_s.push_back(t.number(r, c_t));
    v.x_m.push_back(t.number(r, c_x));
    v.y_m.push_back(t.number(r, c_y));
    v.heading_rad.push_back(t.number(r, c_h));
    v.clearance_m.push_back(t.number(r, c_c));
    v.arm_clearance_m.push_back(t.number(r, c_ac));
    v.arm.push_back(t.number(r, c_arm) != 0.0 ? 1 : 0);
    bool driven = false;
    for (size_t c : c_w) driven = driven || t.number(r, c) != 0.0;
    v.driven.push_back(driven ? 1 : 0);
    for (size_t k = 0; k < num_humans; ++k) {
      v.hx_m[k].push_back(t.number(r, c_hx[k]));
      v.hy_m[k].push_back(t.number(r, c_hy[k]));
    }
    for (int k = 0; k < controller::kNumSensors; ++k) {
      v.reading_m[k].push_back(t.number_or_empty(r, c_s[k]));
    }
  }
  return v;
}

// The numbered markers along one path, as CSV rows "body,label,t_s,x_m,y_m,label_x_m,
// label_y_m". Labels sit `offset_m` to the left of the direction of travel (`side` +1) or to
// its right (-1); a marker at rest keeps the side of the last direction it had.
std::string step_rows(const std::string& body, const TraceView& v, const std::vector<double>& xs,
                      const std::vector<double>& ys, double step_s, double end_s, double side,
                      double offset_m, const std::vector<sim::Vec2>& reference) {
  std::string out;
  int first = 1, last = 1;
  size_t at = 0;
  sim::Vec2 normal{0.0, side};
  auto flush = [&] {
    const std::string label =
        first == last ? fmt::format("{}", first) : fmt::format("{}–{}", first, last);
    sim::Vec2 d = v.direction(xs, ys, at);
    if (d.norm() == 0.0) d = reference[at];
    if (d.norm() > 0.0) normal = side * sim::Vec2{-d.y(), d.x()};
    out +=
        fmt::format("{},{},{:.2f},{:.4f},{:.4f},{:.4f},{:.4f}\n", body, label, (first - 1) * step_s,
                    xs[at], ys[at], xs[at] + offset_m * normal.x(), ys[at] + offset_m * normal.y());
  };
  for (int n = 2; (n - 1) * step_s <= end_s + 1e-9; ++n) {
    const size_t i = v.row_at((n - 1) * step_s);
    if (std::hypot(xs[i] - xs[at], ys[i] - ys[at]) < kSameSpotM) {
      last = n;
      continue;
    }
    flush();
    first = last = n;
    at = i;
  }
  flush();
  return out;
}

// Axis ranges of a paths panel, m.
struct Box2 {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  void add(double x, double y, double r) {
    x0 = std::min(x0, x - r);
    x1 = std::max(x1, x + r);
    y0 = std::min(y0, y - r);
    y1 = std::max(y1, y + r);
  }
  void add(const Box2& b) {
    add(b.x0, b.y0, 0.0);
    add(b.x1, b.y1, 0.0);
  }
  // rounded out to 0.1 m with a margin
  Box2 padded(double pad_m) const {
    Box2 b;
    b.x0 = std::floor((x0 - pad_m) * 10.0) / 10.0;
    b.x1 = std::ceil((x1 + pad_m) * 10.0) / 10.0;
    b.y0 = std::floor((y0 - pad_m) * 10.0) / 10.0;
    b.y1 = std::ceil((y1 + pad_m) * 10.0) / 10.0;
    return b;
  }
};

// Everything the gnuplot snippets need to know about one run.
struct RunPlot {
  std::string prefix;  // data folder relative to the script, "" or "DIR/"
  size_t humans = 1;
  double safe_m = 0.5, base_m = 0.25, top_speed_mps = 0.2, duration_s = 1.0;
  double min_clearance_m = 0.0;
  int contacts = 0;
  bool reacted = false;
  Box2 paths;
  double clearance_lo_m = -0.1, clearance_hi_m = 1.0;
};

// The robot at a few instants, for the safe circle: the start, the first reaction and the
// closest approach. Instants where the robot has not moved share a circle and its label.
struct Circle {
  double t_s, x_m, y_m;
  std::string label;
};

std::vector<Circle> safe_circles(const TraceView& v, const core::RunOutput& run) {
  std::vector<std::pair<double, std::string>> instants = {{0.0, "start"}};
  if (!run.events.empty()) {
    const double t = static_cast<double>(run.events.front().t_us) * 1e-6;
    instants.emplace_back(t, fmt::format("first reaction {:.1f} s", t));
  }
  const size_t closest = static_cast<size_t>(
      std::min_element(v.clearance_m.begin(), v.clearance_m.end()) - v.clearance_m.begin());
  instants.emplace_back(v.t_s[closest], fmt::format("closest {:.1f} s", v.t_s[closest]));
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

Box2 path_box(const core::Scenario& scenario, const TraceView& v, const core::RunOutput& run) {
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

RunPlot describe(const std::string& prefix, const core::Scenario& scenario,
                 const core::RunOutput& run, const TraceView& v) {
  RunPlot p;
  p.prefix = prefix;
  p.humans = scenario.humans.size();
  p.safe_m = run.safe_distance_m;
  p.base_m = scenario.platform.base_radius_m;
  p.top_speed_mps = scenario.platform.top_speed_mps;
  p.duration_s = v.t_s.back();
  p.min_clearance_m = run.summary.min_clearance_m;
  p.contacts = run.summary.contacts;
  p.reacted = !run.events.empty();
  p.paths = path_box(scenario, v, run);
  double hi = 0.0;
  for (double c : v.clearance_m) hi = std::max(hi, std::isfinite(c) ? c : 0.0);
  for (double c : v.arm_clearance_m) hi = std::max(hi, std::isfinite(c) ? c : 0.0);
  p.clearance_lo_m = std::min(-0.1, std::floor((p.min_clearance_m - 0.05) * 10.0) / 10.0);
  p.clearance_hi_m = std::max(p.safe_m + 0.2, std::ceil(hi * 10.0 + 0.2) / 10.0);
  return p;
}

// Height of a one-panel x-y figure `width_px` wide whose equal-scale axes span `box`, px:
// the plot area keeps the data's aspect, plus room for the title, labels and legend below.
int paths_height_px(const Box2& box, int width_px) {
  const double plot_w = width_px - 110.0;
  return static_cast<int>(std::lround(
      std::clamp(plot_w * (box.y1 - box.y0) / (box.x1 - box.x0), 200.0, 900.0) + 190.0));
}

// x2 tics that name the paper's steps along a time axis (at most about ten labels).
std::string step_tics(double step_s, double end_s) {
  const int steps = static_cast<int>(std::floor(end_s / step_s + 1e-9)) + 1;
  const int every = std::max(1, (steps + 9) / 10);
  std::string tics;
  for (int n = 1; n <= steps; n += every) {
    tics += fmt::format("{}'{}' {:.3f}", tics.empty() ? "" : ", ", n, (n - 1) * step_s);
  }
  return fmt::format("set x2tics ({}) nomirror\nset xtics nomirror\n", tics);
}

std::string margins(double l, double r, double b, double t) {
  return fmt::format(
      "set lmargin at screen {:.4f}; set rmargin at screen {:.4f}; "
      "set bmargin at screen {:.4f}; set tmargin at screen {:.4f}\n",
      l, r, b, t);
}

// One body's path from trace.csv (columns X_COL, Y_COL) with its step markers and labels
// from steps.csv (rows whose `body` is BODY): three plot elements, no leading comma.
std::string body_path(const std::string& d, const std::string& x_col, const std::string& y_col,
                      const std::string& body, const char* colour, const std::string& title,
                      int label_font_pt) {
  return fmt::format(
      "'{0}trace.csv' using '{1}':'{2}' with lines lw 2 lc rgb '{4}' title '{5}', \\\n"
      "     '{0}steps.csv' using (strcol('body') eq '{3}' ? column('x_m') : NaN):'y_m' "
      "with points pt 7 ps 0.5 lc rgb '{4}' notitle, \\\n"
      "     '' using (strcol('body') eq '{3}' ? column('label_x_m') : NaN):'label_y_m':'label' "
      "with labels center font ',{6}' tc rgb '{4}' notitle",
      d, x_col, y_col, body, colour, title, label_font_pt);
}

// Panel (a): paths, markers, safe circles, cones. `key` places the legend.
std::string paths_panel(const RunPlot& p, const Box2& box, const std::string& key,
                        int label_font_pt) {
  const std::string& d = p.prefix;
  std::string s = fmt::format(
      "set size ratio -1\n"
      "set xrange [{:.2f}:{:.2f}]\nset yrange [{:.2f}:{:.2f}]\n"
      "set xtics 0.5\nset ytics 0.5\nset mxtics 5\nset mytics 5\n"
      "set xlabel 'x (m)'\nset ylabel 'y (m)'\n"
      "set grid xtics ytics\n"
      "{}\n",
      box.x0, box.x1, box.y0, box.y1, key);
  s += "plot ";
  // safe circles and the robot disc at a few instants, labelled by time
  s += fmt::format(
      "NaN with lines lw 1.5 dt 2 lc rgb '{1}' title sprintf('safe distance %.2f m', {2}), \\\n"
      "     '{0}circles.csv' using 'x_m':'y_m':'safe_radius_m' with circles lw 1.5 dt 2 "
      "lc rgb '{1}' notitle, \\\n"
      "     '' using 'x_m':'y_m':'base_radius_m' with circles lw 1 lc rgb '{3}' notitle, \\\n"
      "     '' using 'label_x_m':'label_y_m':'label' with labels "
      "font ',{4}' tc rgb '{1}' notitle, \\\n",
      d, kSafeColour, p.safe_m, kRobotColour, label_font_pt);
  if (p.reacted) {
    s += fmt::format(
        "     '{0}cones.csv' using 'x_m':'y_m' with filledcurves closed fs transparent solid 0.2 "
        "noborder lc rgb '{1}' title 'sensor cones, 1st reaction', \\\n"
        "     '' using 'x_m':(column('fired') > 0 ? column('y_m') : NaN) with lines lw 2 "
        "lc rgb '{1}' notitle, \\\n",
        d, kConeColour);
  }
  s += "     " +
       body_path(d, "robot_x_m", "robot_y_m", "robot", kRobotColour, "robot", label_font_pt);
  for (size_t k = 1; k <= p.humans; ++k) {
    const std::string who = p.humans == 1 ? "person" : fmt::format("person {}", k);
    s += ", \\\n     " + body_path(d, fmt::format("h{}_x_m", k), fmt::format("h{}_y_m", k),
                                   fmt::format("h{}", k), person_colour(k - 1), who, label_font_pt);
  }
  s += "\nset size noratio\nset mxtics default\nset mytics default\n";
  return s;
}

// Panel (b): clearance over time with the safe distance and contacts.
std::string clearance_panel(const RunPlot& p, double t_end, double lo, double hi,
                            const std::string& key, bool xlabel) {
  const std::string& d = p.prefix;
  std::string s = fmt::format(
      "set xrange [0:{0:.2f}]\nset x2range [0:{0:.2f}]\nset yrange [{1:.2f}:{2:.2f}]\n"
      "set xlabel '{5}'\nset ylabel 'clearance (m)'\n"
      "set grid xtics ytics\n{3}\n"
      "set object 1 rect from graph 0, first 0 to graph 1, first {4} behind "
      "fc rgb '#fff3d6' fs solid 1 noborder\n"
      "set object 2 rect from graph 0, first {1:.2f} to graph 1, first 0 behind "
      "fc rgb '#fbd5d5' fs solid 1 noborder\n",
      t_end, lo, hi, key, p.safe_m, xlabel ? "time (s)" : "");
  s += fmt::format(
      "plot '{0}trace.csv' using 't_s':'clearance_m' with lines lw 2 lc rgb '{1}' "
      "title 'rim to person', \\\n"
      "     '' using 't_s':'arm_clearance_m' with lines lw 1 dt 3 lc rgb '#555555' "
      "title 'arm tip to person', \\\n"
      "     {2} with lines lw 1.5 dt 2 lc rgb '{3}' title sprintf('safe distance %.2f m', {2})",
      d, kRobotColour, p.safe_m, kSafeColour);
  if (p.contacts > 0) {
    s += fmt::format(
        ", \\\n     '{0}trace.csv' using 't_s':(column('clearance_m') <= 0 ? "
        "column('clearance_m') : NaN) with points pt 7 ps 0.35 lc rgb '#d62728' "
        "title 'contact'",
        d);
  }
  s += "\nunset object 1\nunset object 2\n";
  return s;
}

// Panel (c), upper strip: arm reaction 0/1.
std::string arm_strip(const RunPlot& p, double t_end, bool xlabels) {
  return fmt::format(
      "set xrange [0:{0:.2f}]\nset x2range [0:{0:.2f}]\nset yrange [-0.15:1.25]\n"
      "set ytics ('0' 0, '1' 1)\nset ylabel 'arm (0/1)'\n"
      "set grid xtics\nunset key\n{2}"
      "plot '{1}motion.csv' using 't_s':'arm_reacting' with filledcurves y=0 "
      "fs transparent solid 0.35 lc rgb '{3}' notitle, \\\n"
      "     '' using 't_s':'arm_reacting' with steps lw 2 lc rgb '{3}' notitle\n"
      "set ytics autofreq\nset format x '%g'\n",
      t_end, p.prefix, xlabels ? "set xlabel 'time (s)'\n" : "set xlabel ''\nset format x ''\n",
      person_colour(1));
}

// Panel (c), lower strip: base speed, shaded while the wheels are driven.
std::string base_strip(const RunPlot& p, double t_end, double speed_max) {
  return fmt::format(
      "set xrange [0:{0:.2f}]\nset yrange [0:{1:.3f}]\nunset x2tics\nset xtics mirror\n"
      "set ytics 0.1\nset ylabel 'base (m/s)'\nset xlabel 'time (s)'\n"
      "set grid xtics ytics\nunset key\n"
      "plot '{2}motion.csv' using 't_s':(column('base_driven') > 0 ? {1:.3f} : 0) with "
      "filledcurves "
      "y=0 fs transparent solid 0.12 noborder lc rgb '{3}' notitle, \\\n"
      "     '' using 't_s':'base_speed_mps' with lines lw 2 lc rgb '{3}' notitle\n"
      "set ytics autofreq\n",
      t_end, speed_max, p.prefix, kRobotColour);
}

}  // namespace

RunFigureData write_run_figure_data(const std::filesystem::path& run_dir,
                                    const core::Scenario& scenario, const core::RunOutput& run,
                                    const RunFigureOptions& options) {
  const TraceView v = parse_trace(run, scenario.humans.size());
  if (v.rows() < 2) throw std::invalid_argument("run figures need a trace of two rows or more");
  std::filesystem::create_directories(run_dir);
  RunFigureData out;
  out.steps = run_dir / "steps.csv";
  out.motion = run_dir / "motion.csv";
  out.circles = run_dir / "circles.csv";
  out.cones = run_dir / "cones.csv";
  const double end_s = v.t_s.back();

  // numbered markers: the paper's steps, step 1 at t = 0. People's labels go to the left of
  // their path, the robot's to the side away from the first person's, so that a robot
  // fleeing along a person's line keeps the two rows of numbers apart.
  const Box2 box = path_box(scenario, v, run).padded(0.05);
  const double offset_m = 0.035 * std::max(box.x1 - box.x0, box.y1 - box.y0);
  std::vector<sim::Vec2> person_dir(v.rows(), sim::Vec2{0.0, 0.0}), robot_dir = person_dir;
  std::vector<sim::Vec2> robot_ref(v.rows(), sim::Vec2{0.0, 0.0});
  for (size_t i = 0; i < v.rows(); ++i) {
    if (!v.hx_m.empty()) person_dir[i] = v.direction(v.hx_m[0], v.hy_m[0], i);
    robot_dir[i] = v.direction(v.x_m, v.y_m, i);
  }
  std::string steps = "body,label,t_s,x_m,y_m,label_x_m,label_y_m\n";
  for (size_t k = 0; k < v.hx_m.size(); ++k) {
    steps += step_rows(fmt::format("h{}", k + 1), v, v.hx_m[k], v.hy_m[k], options.step_s, end_s,
                       1.0, offset_m, robot_ref);
  }
  // the robot's side: opposite the person's when they travel the same way
  double along = 0.0;
  for (size_t i = 0; i < v.rows(); ++i) along += robot_dir[i].dot(person_dir[i]);
  steps += step_rows("robot", v, v.x_m, v.y_m, options.step_s, end_s, along >= 0.0 ? -1.0 : 1.0,
                     offset_m, person_dir);
  io::write_file_atomic(out.steps, steps);

  // arm and base over time; speed by a central difference over 80 ms, which keeps the
  // trace's 0.1 mm rounding below 2 mm/s
  std::string motion = "t_s,arm_reacting,base_driven,base_speed_mps\n";
  for (size_t i = 0; i < v.rows(); ++i) {
    const size_t a = i >= 4 ? i - 4 : 0, b = std::min(v.rows() - 1, i + 4);
    const double dt = v.t_s[b] - v.t_s[a];
    const double speed = dt > 0.0 ? std::hypot(v.x_m[b] - v.x_m[a], v.y_m[b] - v.y_m[a]) / dt : 0.0;
    motion += fmt::format("{:.2f},{},{},{:.4f}\n", v.t_s[i], v.arm[i], v.driven[i], speed);
  }
  io::write_file_atomic(out.motion, motion);

  if (!run.events.empty())
    out.first_reaction_s = static_cast<double>(run.events.front().t_us) * 1e-6;
  const std::vector<Circle> drawn = safe_circles(v, run);
  // the first circle is labelled above, the others below, so labels keep off each other
  std::string circles = "t_s,x_m,y_m,base_radius_m,safe_radius_m,label,label_x_m,label_y_m\n";
  const double base = scenario.platform.base_radius_m, safe = base + run.safe_distance_m;
  for (size_t i = 0; i < drawn.size(); ++i) {
    const Circle& c = drawn[i];
    const double label_y = i == 0 ? c.y_m + safe + kCircleLabelM : c.y_m - safe - kCircleLabelM;
    circles += fmt::format("{:.2f},{:.4f},{:.4f},{:.4f},{:.4f},{},{:.4f},{:.4f}\n", c.t_s, c.x_m,
                           c.y_m, base, safe, c.label, c.x_m, label_y);
  }
  io::write_file_atomic(out.circles, circles);

  // the six cones at the first reaction, out to the safe distance; the sensors that read
  // inside it then are marked fired
  std::string cones = "sensor,fired,x_m,y_m\n";
  if (out.first_reaction_s >= 0.0) {
    const size_t i = v.row_after(out.first_reaction_s);
    const double half = 0.5 * scenario.sensors.cone_deg * kDegToRad;
    for (int k = 0; k < controller::kNumSensors; ++k) {
      const double axis = v.heading_rad[i] + controller::kSensorBearingDeg[k] * kDegToRad;
      const double ox = v.x_m[i] + scenario.sensors.ring_radius_m * std::cos(axis);
      const double oy = v.y_m[i] + scenario.sensors.ring_radius_m * std::sin(axis);
      const auto& r = v.reading_m[k][i];
      const int fired = r && *r < run.safe_distance_m ? 1 : 0;
      cones += fmt::format("{},{},{:.4f},{:.4f}\n", k + 1, fired, ox, oy);
      constexpr int kArcPoints = 12;
      for (int j = 0; j <= kArcPoints; ++j) {
        const double a = axis - half + 2.0 * half * j / kArcPoints;
        cones += fmt::format("{},{},{:.4f},{:.4f}\n", k + 1, fired,
                             ox + run.safe_distance_m * std::cos(a),
                             oy + run.safe_distance_m * std::sin(a));
      }
      cones += fmt::format("{},{},{:.4f},{:.4f}\n\n", k + 1, fired, ox, oy);
    }
  }
  io::write_file_atomic(out.cones, cones);
  return out;
}

std::vector<plot::FigureFiles> draw_run_figures(const std::filesystem::path& run_dir,
                                                const core::Scenario& scenario,
                                                const core::RunOutput& run,
                                                const RunFigureOptions& options) {
  write_run_figure_data(run_dir, scenario, run, options);
  const TraceView v = parse_trace(run, scenario.humans.size());
  const RunPlot p = describe("", scenario, run, v);
  const std::string title = fmt::format("{}, {}: ", run.scenario, run.algorithm);
  const std::string head = "set datafile separator ','\nset datafile missing ''\n";
  std::vector<plot::FigureFiles> out;

  // (a) paths: the legend below, so it never covers a path
  const Box2 box = p.paths.padded(0.05);
  out.push_back(plot::draw_figure(
      run_dir / "paths",
      head +
          fmt::format("set title '{}(a) paths; numbers are steps, {:g} s apart' noenhanced\n",
                      title, options.step_s) +
          paths_panel(p, box, "set key below horizontal maxcols 2 width -2 font ',10'", 9),
      plot::FigureSize{640, paths_height_px(box, 640), 11}));

  // (b) clearance
  out.push_back(
      plot::draw_figure(run_dir / "clearance",
                        head + fmt::format("set title '{}(b) clearance' noenhanced\n", title) +
                            step_tics(options.step_s, p.duration_s) +
                            fmt::format("set x2label 'step' offset 0,-0.5\n") +
                            clearance_panel(p, p.duration_s, p.clearance_lo_m, p.clearance_hi_m,
                                            "set key below horizontal width -1 font ',10'", true),
                        plot::FigureSize{640, 420, 11}));

  // (c) arm reaction above, base motion below, one time axis
  const double speed_max = std::ceil(p.top_speed_mps * 12.0) / 10.0;
  out.push_back(plot::draw_figure(
      run_dir / "reaction",
      head + "set multiplot\n" +
          fmt::format("set title '{}(c) arm reaction and base motion' noenhanced\n", title) +
          margins(0.14, 0.96, 0.56, 0.82) + step_tics(options.step_s, p.duration_s) +
          "set x2label 'step' offset 0,-0.5\n" + arm_strip(p, p.duration_s, false) +
          "unset title\nunset x2label\n" + margins(0.14, 0.96, 0.13, 0.52) +
          base_strip(p, p.duration_s, speed_max) + "unset multiplot\n",
      plot::FigureSize{640, 420, 11}));
  return out;
}

plot::FigureFiles draw_comparison_figure(const std::filesystem::path& stem,
                                         const core::Scenario& scenario,
                                         const std::vector<core::RunOutput>& runs,
                                         const std::vector<std::string>& run_dirs,
                                         const RunFigureOptions& options) {
  if (runs.empty() || runs.size() != run_dirs.size()) {
    throw std::invalid_argument("draw_comparison_figure: one run directory per run");
  }
  std::vector<RunPlot> plots;
  Box2 box;
  double t_end = 0.0, lo = 0.0, hi = 0.0, speed = 0.0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const TraceView v = parse_trace(runs[i], scenario.humans.size());
    std::string prefix = run_dirs[i];
    if (!prefix.empty() && prefix.back() != '/') prefix += '/';
    plots.push_back(describe(prefix, scenario, runs[i], v));
    box.add(plots.back().paths);
    t_end = std::max(t_end, plots.back().duration_s);
    lo = std::min(lo, plots.back().clearance_lo_m);
    hi = std::max(hi, plots.back().clearance_hi_m);
    speed = std::max(speed, plots.back().top_speed_mps);
  }
  const Box2 shared = box.padded(0.05);
  const double speed_max = std::ceil(speed * 12.0) / 10.0;
  const int n = static_cast<int>(runs.size());

  // a grid of hand-placed cells (in pixels from the top left), so that the time axes line up
  // across the columns and the x-y cell has the aspect of its equal-scale axes
  constexpr int kWidthPx = 1100, kLeftPx = 85, kRightPx = 25, kGapPx = 85;
  const double col_px = static_cast<double>(kWidthPx - kLeftPx - kRightPx - kGapPx * (n - 1)) / n;
  const double paths_px =
      std::clamp(col_px * (shared.y1 - shared.y0) / (shared.x1 - shared.x0), 200.0, 700.0);
  struct Band {
    double top_px, bottom_px;
  };
  double y = 40.0;  // the figure title
  auto band = [&y](double gap_px, double height_px) {
    y += gap_px;
    const Band b{y, y + height_px};
    y += height_px;
    return b;
  };
  const Band paths = band(55.0, paths_px);  // two-line column title above
  const Band clear = band(115.0, 230.0);    // x label, ticks, step axis above
  const Band arm = band(30.0, 80.0);        // clearance tick labels above
  const Band base = band(10.0, 120.0);
  const Band legend = band(60.0, 55.0);  // tick labels and time label above
  const int height_px = static_cast<int>(std::lround(y + 10.0));
  const double h = height_px;
  auto cell = [&](double l_px, double r_px, const Band& b) {
    return margins(l_px / kWidthPx, r_px / kWidthPx, 1.0 - b.bottom_px / h, 1.0 - b.top_px / h);
  };

  std::string body = "set datafile separator ','\nset datafile missing ''\nset multiplot\n";
  body += fmt::format(
      "set label 99 '{}: the algorithms side by side; numbers are steps, {:g} s apart' at "
      "screen 0.5, screen {:.4f} center font ',14' noenhanced\n",
      scenario.name, options.step_s, 1.0 - 22.0 / h);
  for (int i = 0; i < n; ++i) {
    const RunPlot& p = plots[i];
    const double l = kLeftPx + i * (col_px + kGapPx), r = l + col_px;
    body += fmt::format(
        "set title \"{}\\nmin clearance {:.3f} m, {} contact(s)\" font ',13' noenhanced\n",
        runs[i].algorithm, p.min_clearance_m, p.contacts);
    body += cell(l, r, paths) + paths_panel(p, shared, "unset key", 9);
    if (i == 0) body += "unset label 99\n";
    body += "unset title\nset xtics autofreq\nset ytics autofreq\n";
    body += cell(l, r, clear) + step_tics(options.step_s, t_end) +
            "set x2label 'step' offset 0,-0.6\n" +
            clearance_panel(p, t_end, lo, hi, "unset key", false) + "unset x2label\nunset x2tics\n";
    body += cell(l, r, arm) + arm_strip(p, t_end, false);
    body += cell(l, r, base) + base_strip(p, t_end, speed_max);
  }

  // one legend for every panel, in a strip of its own below them
  body +=
      cell(kLeftPx, kWidthPx - kRightPx, legend) +
      fmt::format(
          "unset border\nunset tics\nunset xlabel\nunset ylabel\nunset x2label\nunset grid\n"
          "set xrange [0:1]\nset yrange [0:1]\n"
          "set key inside center center horizontal maxrows 2 width 1 font ',11'\n"
          "plot NaN with lines lw 2 lc rgb '{0}' title 'robot', \\\n"
          "     NaN with lines lw 2 lc rgb '{1}' title 'person', \\\n"
          "     NaN with lines lw 1.5 dt 2 lc rgb '{2}' title sprintf('safe distance %.2f m', "
          "{3}), \\\n"
          "     NaN with filledcurves fs transparent solid 0.3 noborder lc rgb '{4}' "
          "title 'sensor cones, 1st reaction', \\\n"
          "     NaN with lines lw 2 lc rgb '{0}' title 'clearance, rim to person', \\\n"
          "     NaN with lines lw 1 dt 3 lc rgb '#555555' title 'arm tip to person', \\\n"
          "     NaN with points pt 7 lc rgb '#d62728' title 'contact', \\\n"
          "     NaN with filledcurves fs transparent solid 0.35 lc rgb '{5}' title 'arm tilted'\n",
          kRobotColour, person_colour(0), kSafeColour, plots[0].safe_m, kConeColour,
          person_colour(1));
  body += "unset multiplot\n";
  return plot::draw_figure(stem, body, plot::FigureSize{kWidthPx, height_px, 12});
}

}  // namespace hribench::repro
