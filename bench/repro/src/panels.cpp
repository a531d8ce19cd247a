#include "hribench/repro/panels.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "hribench/controller/platform.h"
#include "hribench/plot/style.h"
#include "run_view.h"

namespace hribench::repro {
namespace {

using detail::Box2;
using detail::path_box;
using detail::TraceView;
using plot::style::screen_margins;

constexpr const char* kRobotColour = plot::style::kBlue;
// Six people get tab10's six hues that the robot, cones and safe distance leave free; the
// next six the same hues lightened (tab20's pairs), so that a crowd of up to 12 has no
// repeated colour.
constexpr const char* kPersonColours[] = {plot::style::kRed,   plot::style::kPurple,
                                          plot::style::kBrown, plot::style::kPink,
                                          plot::style::kOlive, plot::style::kCyan,
                                          "#ff9896",           "#c5b0d5",
                                          "#c49c94",           "#f7b6d2",
                                          "#dbdb8d",           "#9edae5"};
constexpr const char* kSafeColour = plot::style::kGreen;
constexpr const char* kConeColour = plot::style::kOrange;
constexpr const char* kArmTipColour = plot::style::kDarkGrey;
constexpr const char* kContactColour = plot::style::kRed;

// The colour of person k (from 0). Past the table, hues a golden angle apart (137.5 deg)
// at the table's saturation and value, so that any number of people stay apart.
std::string person_colour(size_t k) {
  if (k < std::size(kPersonColours)) return kPersonColours[k];
  const double h = std::fmod(static_cast<double>(k) * 137.508, 360.0) / 60.0;
  const double s = 0.75, v = 0.8, c = v * s, x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
  const int sector = static_cast<int>(h);
  const double rgb[6][3] = {{c, x, 0}, {x, c, 0}, {0, c, x}, {0, x, c}, {x, 0, c}, {c, 0, x}};
  const auto byte = [&](int i) {
    return static_cast<int>(std::lround((rgb[sector][i] + v - c) * 255.0));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(0), byte(1), byte(2));
}

// Everything the gnuplot snippets need to know about one run.
struct RunPlot {
  std::string prefix;  // data folder relative to the script, "" or "DIR/"
  size_t humans = 1;
  double safe_m = 0.5, base_m = 0.25, top_speed_mps = 0.2, duration_s = 1.0;
  double min_clearance_m = 0.0;
  int contacts = 0;
  bool reacted = false;
  bool people_known = true;  // false: a recording without a track (no person, no clearance)
  std::string robot_title = "robot";  // "robot (dead-reckoned)" for a recording
  Box2 paths;
  double clearance_lo_m = -0.1, clearance_hi_m = 1.0;
};

RunPlot describe(const std::string& prefix, const core::Scenario& scenario, const FigureRun& run,
                 const TraceView& v) {
  RunPlot p;
  p.prefix = prefix;
  p.humans = scenario.humans.size();
  p.safe_m = run.safe_distance_m;
  p.base_m = scenario.platform.base_radius_m;
  p.top_speed_mps = scenario.platform.top_speed_mps;
  p.duration_s = v.t_s.back();
  p.min_clearance_m = run.min_clearance_m;
  p.contacts = run.contacts;
  p.reacted = run.first_reaction_us.has_value();
  p.people_known = run.people_known;
  if (!run.pose.empty()) p.robot_title = fmt::format("robot ({})", run.pose);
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

// One body's path from trace.csv (columns X_COL, Y_COL) with its step markers and labels
// from steps.csv (rows whose `body` is BODY): three plot elements, no leading comma.
std::string body_path(const std::string& d, const std::string& x_col, const std::string& y_col,
                      const std::string& body, const std::string& colour, const std::string& title,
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
       body_path(d, "robot_x_m", "robot_y_m", "robot", kRobotColour, p.robot_title, label_font_pt);
  for (size_t k = 1; k <= p.humans; ++k) {
    const std::string who = p.humans == 1 ? "person" : fmt::format("person {}", k);
    if (!p.people_known) {
      // nothing to draw; gnuplot would drop an empty column's key entry, so name it here
      s += fmt::format(", \\\n     NaN with lines lw 2 dt 2 lc rgb '{}' title '{} not tracked'",
                       person_colour(k - 1), who);
      continue;
    }
    s += ", \\\n     " + body_path(d, fmt::format("h{}_x_m", k), fmt::format("h{}_y_m", k),
                                   fmt::format("h{}", k), person_colour(k - 1), who, label_font_pt);
  }
  s += "\nset size noratio\nset mxtics default\nset mytics default\n";
  return s;
}

// The legend of panel (b) on its own: one row below the time axis, its box a line and a half
// taller than its text, so that it keeps clear of the axis label above it.
constexpr const char* kClearanceKey =
    "set key below horizontal maxcols 3 width -2 samplen 2 height 1.5 font ',10'";

// Panel (b): clearance over time with the safe distance and contacts.
std::string clearance_panel(const RunPlot& p, double t_end, double lo, double hi,
                            const std::string& key, bool xlabel) {
  const std::string& d = p.prefix;
  std::string s = fmt::format(
      "set xrange [0:{0:.2f}]\nset x2range [0:{0:.2f}]\nset yrange [{1:.2f}:{2:.2f}]\n"
      "set xlabel '{5}'\nset ylabel 'clearance (m)'\n"
      "set grid xtics ytics\n{3}\n"
      "set object 1 rect from graph 0, first 0 to graph 1, first {4} behind "
      "fc rgb '{6}' fs solid 1 noborder\n"
      "set object 2 rect from graph 0, first {1:.2f} to graph 1, first 0 behind "
      "fc rgb '{7}' fs solid 1 noborder\n",
      t_end, lo, hi, key, p.safe_m, xlabel ? "time (s)" : "", plot::style::kUnsafeBand,
      plot::style::kContactBand);
  s += fmt::format(
      "plot '{0}trace.csv' using 't_s':'clearance_m' with lines lw 2 lc rgb '{1}' "
      "title 'rim to person', \\\n"
      "     '' using 't_s':'arm_clearance_m' with lines lw 1 dt 3 lc rgb '{4}' "
      "title 'arm tip to person', \\\n"
      "     {2} with lines lw 1.5 dt 2 lc rgb '{3}' title sprintf('safe distance %.2f m', {2})",
      d, kRobotColour, p.safe_m, kSafeColour, kArmTipColour);
  if (p.contacts > 0) {
    s += fmt::format(
        ", \\\n     '{0}trace.csv' using 't_s':(column('clearance_m') <= 0 ? "
        "column('clearance_m') : NaN) with points pt 7 ps 0.35 lc rgb '{1}' "
        "title 'contact'",
        d, kContactColour);
  }
  s += "\nunset object 1\nunset object 2\n";
  return s;
}

// Panel (b) of a recording without a track, which knows no clearance: what the sonars read
// (the robot's own view of the people), against the safe distance.
std::string readings_panel(const RunPlot& p, double t_end, const std::string& key) {
  const std::string& d = p.prefix;
  std::string s = fmt::format(
      "set xrange [0:{0:.2f}]\nset x2range [0:{0:.2f}]\nset yrange [0:4.2]\n"
      "set xlabel 'time (s)'\nset ylabel 'sonar reading (m)'\n"
      "set grid xtics ytics\n{1}\n"
      "set object 1 rect from graph 0, first 0 to graph 1, first {2} behind "
      "fc rgb '{3}' fs solid 1 noborder\n"
      "plot ",
      t_end, key, p.safe_m, plot::style::kUnsafeBand);
  // one colour per sensor (the safe distance keeps its green)
  constexpr const char* kSensorColours[controller::kNumSensors] = {
      plot::style::kBlue,   plot::style::kOrange, plot::style::kRed,
      plot::style::kPurple, plot::style::kBrown,  plot::style::kPink};
  for (int k = 1; k <= controller::kNumSensors; ++k) {
    s += fmt::format(
        "'{}trace.csv' using 't_s':'s{}_m' with points pt 7 ps 0.3 lc rgb '{}' "
        "title 's{}', \\\n     ",
        d, k, kSensorColours[k - 1], k);
  }
  s += fmt::format(
      "{0} with lines lw 1.5 dt 2 lc rgb '{1}' title sprintf('safe distance %.2f m', "
      "{0})\nunset object 1\n",
      p.safe_m, kSafeColour);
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

std::vector<plot::FigureFiles> draw_run_figures(const std::filesystem::path& run_dir,
                                                const core::Scenario& scenario,
                                                const FigureRun& run,
                                                const RunFigureOptions& options) {
  write_run_figure_data(run_dir, scenario, run, options);
  const TraceView v(run, scenario.humans.size());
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

  // (b) clearance; a recording without a track knows none: its sonar readings instead
  if (!p.people_known) {
    out.push_back(plot::draw_figure(
        run_dir / "readings",
        head +
            fmt::format("set title '{}(b) sonar readings (no track: clearance unknown)' "
                        "noenhanced\n",
                        title) +
            step_tics(options.step_s, p.duration_s) + "set x2label 'step' offset 0,-0.5\n" +
            readings_panel(p, p.duration_s, "set key below horizontal maxcols 4 font ',10'"),
        plot::FigureSize{640, 420, 11}));
  } else {
    out.push_back(
        plot::draw_figure(run_dir / "clearance",
                          head + fmt::format("set title '{}(b) clearance' noenhanced\n", title) +
                              step_tics(options.step_s, p.duration_s) +
                              fmt::format("set x2label 'step' offset 0,-0.5\n") +
                              clearance_panel(p, p.duration_s, p.clearance_lo_m, p.clearance_hi_m,
                                              kClearanceKey, true),
                          plot::FigureSize{640, 420, 11}));
  }

  // (c) arm reaction above, base motion below, one time axis
  const double speed_max = std::ceil(p.top_speed_mps * 12.0) / 10.0;
  out.push_back(plot::draw_figure(
      run_dir / "reaction",
      head + "set multiplot\n" +
          fmt::format("set title '{}(c) arm reaction and base motion' noenhanced\n", title) +
          screen_margins(0.14, 0.96, 0.56, 0.82) + step_tics(options.step_s, p.duration_s) +
          "set x2label 'step' offset 0,-0.5\n" + arm_strip(p, p.duration_s, false) +
          "unset title\nunset x2label\n" + screen_margins(0.14, 0.96, 0.13, 0.52) +
          base_strip(p, p.duration_s, speed_max) + "unset multiplot\n",
      plot::FigureSize{640, 420, 11}));
  return out;
}

plot::FigureFiles draw_comparison_figure(const std::filesystem::path& stem,
                                         const core::Scenario& scenario,
                                         const std::vector<FigureRun>& runs,
                                         const std::vector<std::string>& run_dirs,
                                         const RunFigureOptions& options) {
  if (runs.empty() || runs.size() != run_dirs.size()) {
    throw std::invalid_argument("draw_comparison_figure: one run directory per run");
  }
  std::vector<RunPlot> plots;
  Box2 box;
  double t_end = 0.0, lo = 0.0, hi = 0.0, speed = 0.0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const TraceView v(runs[i], scenario.humans.size());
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
    return screen_margins(l_px / kWidthPx, r_px / kWidthPx, 1.0 - b.bottom_px / h,
                          1.0 - b.top_px / h);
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
          "     NaN with lines lw 1 dt 3 lc rgb '{6}' title 'arm tip to person', \\\n"
          "     NaN with points pt 7 lc rgb '{7}' title 'contact', \\\n"
          "     NaN with filledcurves fs transparent solid 0.35 lc rgb '{5}' title 'arm tilted'\n",
          kRobotColour, person_colour(0), kSafeColour, plots[0].safe_m, kConeColour,
          person_colour(1), kArmTipColour, kContactColour);
  body += "unset multiplot\n";
  return plot::draw_figure(stem, body, plot::FigureSize{kWidthPx, height_px, 12});
}

}  // namespace hribench::repro
