#include "compare_panels.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "hribench/io/files.h"
#include "hribench/plot/style.h"
#include "run_view.h"

namespace hribench::repro::detail {
namespace {

namespace style = plot::style;

// One colour per run, in the order given; red stays for contact, green for the safe distance.
constexpr const char* kRunColours[] = {style::kBlue,  style::kOrange, style::kPurple,
                                       style::kBrown, style::kPink,   style::kDarkGrey};

const char* run_colour(size_t i) {
  return kRunColours[i % std::size(kRunColours)];
}

// "A arm-first, native": the run's label in the keys.
std::string run_name(const CompareRun& r) {
  const auto runner = r.summary.find("runner");
  const bool has_runner = runner != r.summary.end() && runner->is_string();
  return fmt::format("{} {}{}", r.label, r.figure.algorithm,
                     has_runner ? ", " + runner->get<std::string>() : "");
}

// x2 tics that name the paper's steps along a time axis (at most about ten labels).
std::string step_tics(double step_s, double end_s) {
  const int steps = static_cast<int>(std::floor(end_s / step_s + 1e-9)) + 1;
  const int every = std::max(1, (steps + 9) / 10);
  std::string tics;
  for (int n = 1; n <= steps; n += every) {
    tics += fmt::format("{}'{}' {:.3f}", tics.empty() ? "" : ", ", n, (n - 1) * step_s);
  }
  return fmt::format(
      "set x2tics ({}) nomirror\nset xtics nomirror\nset x2label 'step' offset 0,-0.5\n", tics);
}

// One body's path and its numbered steps: three plot elements, no leading comma.
std::string body_path(const std::string& d, const std::string& x_col, const std::string& y_col,
                      const std::string& body, const char* colour, const std::string& line,
                      const std::string& title) {
  return fmt::format(
      "'{0}trace.csv' using '{1}':'{2}' with lines {5} lc rgb '{4}' title '{6}', \\\n"
      "     '{0}steps.csv' using (strcol('body') eq '{3}' ? column('x_m') : NaN):'y_m' "
      "with points pt 7 ps 0.5 lc rgb '{4}' notitle, \\\n"
      "     '' using (strcol('body') eq '{3}' ? column('label_x_m') : NaN):'label_y_m':'label' "
      "with labels center font ',8' tc rgb '{4}' notitle",
      d, x_col, y_col, body, colour, line, title);
}

}  // namespace

std::vector<plot::FigureFiles> draw_overlaid_panels(const std::filesystem::path& out,
                                                    const core::Scenario& scenario,
                                                    const std::vector<CompareRun>& runs,
                                                    const RunFigureOptions& options) {
  if (runs.empty()) throw std::invalid_argument("draw_overlaid_panels: no run");
  const size_t n = runs.size();
  const size_t humans = scenario.humans.size();

  // every run's data in its own folder, and what the axes must hold
  Box2 box;
  double t_end = 0.0, lo = -0.1, hi = 0.0, safe_m = scenario.metrics.safe_distance_m;
  std::vector<std::string> dirs;
  for (const CompareRun& r : runs) {
    FigureRun f = r.figure;
    if (std::isnan(f.safe_distance_m)) f.safe_distance_m = scenario.metrics.safe_distance_m;
    if (&r == &runs.front()) safe_m = f.safe_distance_m;
    const std::filesystem::path dir = out / r.label;
    std::filesystem::create_directories(dir);
    io::write_file_atomic(dir / "trace.csv", io::read_file(r.dir / "trace.csv").value_or(""));
    write_run_figure_data(dir, scenario, f, options);
    dirs.push_back(r.label + "/");
    const TraceView v(f, humans);
    box.add(path_box(scenario, v, f));
    t_end = std::max(t_end, v.t_s.back());
    for (double c : v.clearance_m) {
      if (!std::isfinite(c)) continue;
      hi = std::max(hi, c);
      lo = std::min(lo, std::floor((c - 0.05) * 10.0) / 10.0);
    }
    for (double c : v.arm_clearance_m) {
      if (std::isfinite(c)) hi = std::max(hi, c);
    }
  }
  hi = std::max(safe_m + 0.2, std::ceil(hi * 10.0 + 0.2) / 10.0);
  const std::string head = "set datafile separator ','\nset datafile missing ''\n";
  const std::string scenario_name = runs[0].figure.scenario;
  std::vector<plot::FigureFiles> figures;

  // (a) paths: per run the robot (solid) and each person (dashed), numbered steps, and the
  // safe circle at the run's first reaction
  const Box2 b = box.padded(0.05);
  std::string paths = head + fmt::format(
                                 "set title '{}: (a) paths; numbers are steps, {:g} s apart' "
                                 "noenhanced\n"
                                 "set size ratio -1\n"
                                 "set xrange [{:.2f}:{:.2f}]\nset yrange [{:.2f}:{:.2f}]\n"
                                 "set xtics 0.5\nset ytics 0.5\nset mxtics 5\nset mytics 5\n"
                                 "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset grid xtics ytics\n"
                                 "set key below horizontal maxcols 2 width -2 font ',10' "
                                 "noenhanced\n",
                                 scenario_name, options.step_s, b.x0, b.x1, b.y0, b.y1);
  paths += fmt::format(
      "plot NaN with lines lw 1.5 dt 2 lc rgb '{}' title sprintf('safe distance %.2f m at each "
      "run''s first reaction, in its colour', {})",
      style::kDarkGrey, safe_m);
  for (size_t i = 0; i < n; ++i) {
    const std::string& d = dirs[i];
    const char* c = run_colour(i);
    const std::string name = run_name(runs[i]);
    if (runs[i].figure.first_reaction_us) {
      paths += fmt::format(
          ", \\\n     '{0}circles.csv' using 'x_m':(strstrt(strcol('label'), 'first reaction') "
          "> 0 ? column('y_m') : NaN):'safe_radius_m' with circles lw 1.5 dt 2 lc rgb '{1}' "
          "notitle, \\\n"
          "     '' using 'x_m':(strstrt(strcol('label'), 'first reaction') > 0 ? column('y_m') "
          ": NaN):'base_radius_m' with circles lw 1 lc rgb '{1}' notitle",
          d, c);
    }
    paths += ", \\\n     " +
             body_path(d, "robot_x_m", "robot_y_m", "robot", c, "lw 2", name + ": robot");
    for (size_t k = 1; k <= humans; ++k) {
      const std::string who = humans == 1 ? "person" : fmt::format("person {}", k);
      const std::vector<core::TraceRow>& trace = runs[i].figure.trace;
      const bool known = std::any_of(trace.begin(), trace.end(), [k](const core::TraceRow& row) {
        return !std::isnan(row.people_m[k - 1].x());
      });
      if (!known) {
        // no path to draw; gnuplot would drop an empty file's key entry, so name it here
        paths += fmt::format(
            ", \\\n     NaN with lines lw 1.5 dt 2 lc rgb '{}' title '{}: {} not tracked'", c, name,
            who);
        continue;
      }
      paths += ", \\\n     " + body_path(d, fmt::format("h{}_x_m", k), fmt::format("h{}_y_m", k),
                                         fmt::format("h{}", k), c, "lw 1.5 dt 2",
                                         fmt::format("{}: {}", name, who));
    }
  }
  paths += "\n";
  const double plot_w = 640.0 - 110.0;
  const int paths_h = static_cast<int>(std::lround(
      std::clamp(plot_w * (b.y1 - b.y0) / (b.x1 - b.x0), 200.0, 900.0) + 190.0 + 20.0 * n));
  figures.push_back(plot::draw_figure(out / "paths", paths, plot::FigureSize{640, paths_h, 11}));

  // (b) clearance: per run the rim (solid) and the arm tip (dotted)
  std::string clearance =
      head +
      fmt::format(
          "set title '{0}: (b) clearance' noenhanced\n{1}"
          "set xrange [0:{2:.2f}]\nset x2range [0:{2:.2f}]\nset yrange [{3:.2f}:{4:.2f}]\n"
          "set xlabel 'time (s)'\nset ylabel 'clearance (m)'\nset grid xtics ytics\n"
          "set key below horizontal maxcols 2 width -2 font ',10' noenhanced\n"
          "set object 1 rect from graph 0, first 0 to graph 1, first {5} behind "
          "fc rgb '{6}' fs solid 1 noborder\n"
          "set object 2 rect from graph 0, first {3:.2f} to graph 1, first 0 behind "
          "fc rgb '{7}' fs solid 1 noborder\n"
          "plot {5} with lines lw 1.5 dt 2 lc rgb '{8}' title sprintf('safe distance %.2f m', "
          "{5})",
          scenario_name, step_tics(options.step_s, t_end), t_end, lo, hi, safe_m,
          style::kUnsafeBand, style::kContactBand, style::kGreen);
  for (size_t i = 0; i < n; ++i) {
    const std::string name = run_name(runs[i]);
    if (!runs[i].knows_clearance) {
      clearance += fmt::format(
          ", \\\n     NaN with lines lw 2 lc rgb '{}' title '{}: clearance unknown (no ground "
          "truth)'",
          run_colour(i), name);
      continue;
    }
    clearance += fmt::format(
        ", \\\n     '{0}trace.csv' using 't_s':'clearance_m' with lines lw 2 lc rgb '{1}' "
        "title '{2}: rim to person', \\\n"
        "     '' using 't_s':'arm_clearance_m' with lines lw 1 dt 3 lc rgb '{1}' "
        "title '{2}: arm tip to person'",
        dirs[i], run_colour(i), name);
    if (runs[i].figure.contacts > 0) {
      clearance += fmt::format(
          ", \\\n     '{0}trace.csv' using 't_s':(column('clearance_m') <= 0 ? "
          "column('clearance_m') : NaN) with points pt 7 ps 0.35 lc rgb '{1}' notitle",
          dirs[i], style::kRed);
    }
  }
  clearance += "\n";
  figures.push_back(plot::draw_figure(out / "clearance", clearance,
                                      plot::FigureSize{640, static_cast<int>(420 + 20 * n), 11}));

  // (c) above, one lane per run, shaded while its arm is tilted; below, every run's base
  // speed, on one time axis
  const double speed_max = std::ceil(scenario.platform.top_speed_mps * 12.0) / 10.0;
  const double legend = 0.05 * static_cast<double>(n);
  std::string reaction = head + "set multiplot\n";
  reaction +=
      fmt::format("set title '{}: (c) arm reaction and base motion' noenhanced\n", scenario_name);
  reaction += style::screen_margins(0.14, 0.96, 0.56 + legend * 0.5, 0.82) +
              step_tics(options.step_s, t_end);
  std::string lanes;
  for (size_t i = 0; i < n; ++i) {
    lanes += fmt::format("{}'{}' {:.2f}", i == 0 ? "" : ", ", runs[i].label,
                         static_cast<double>(n - 1 - i) + 0.35);
  }
  reaction += fmt::format(
      "set xrange [0:{0:.2f}]\nset x2range [0:{0:.2f}]\nset yrange [-0.2:{1:.2f}]\n"
      "set ytics ({2}) scale 0\nset ylabel 'arm tilted'\nset grid xtics\nunset key\n"
      "set xlabel ''\nset format x ''\n",
      t_end, static_cast<double>(n) - 0.1, lanes);
  reaction += "plot ";
  for (size_t i = 0; i < n; ++i) {
    const double y0 = static_cast<double>(n - 1 - i);
    reaction += fmt::format(
        "{0}'{1}motion.csv' using 't_s':({2:.2f}):({2:.2f} + 0.7 * column('arm_reacting')) "
        "with filledcurves fs transparent solid 0.45 noborder lc rgb '{3}' notitle, \\\n"
        "     '' using 't_s':({2:.2f} + 0.7 * column('arm_reacting')) with steps lw 1.5 "
        "lc rgb '{3}' notitle",
        i == 0 ? "" : ", \\\n     ", dirs[i], y0, run_colour(i));
  }
  reaction +=
      "\nset ytics autofreq scale default\nset format x '%g'\nunset title\n"
      "unset x2label\nunset x2tics\nset xtics mirror\n";
  reaction += style::screen_margins(0.14, 0.96, 0.13 + legend, 0.52 + legend * 0.5);
  reaction += fmt::format(
      "set xrange [0:{0:.2f}]\nset yrange [0:{1:.3f}]\nset ytics 0.1\n"
      "set ylabel 'base (m/s)'\nset xlabel 'time (s)'\nset grid xtics ytics\n"
      "set key at screen 0.5, screen 0.01 center bottom horizontal maxcols 2 width -2 "
      "font ',10' noenhanced\n",
      t_end, speed_max);
  reaction += "plot ";
  for (size_t i = 0; i < n; ++i) {
    reaction += fmt::format(
        "{0}'{1}motion.csv' using 't_s':'base_speed_mps' with lines lw 2 lc rgb '{2}' "
        "title '{3}: base speed'",
        i == 0 ? "" : ", \\\n     ", dirs[i], run_colour(i), run_name(runs[i]));
  }
  reaction += "\nunset multiplot\n";
  figures.push_back(plot::draw_figure(out / "reaction", reaction,
                                      plot::FigureSize{640, static_cast<int>(440 + 20 * n), 11}));
  return figures;
}

}  // namespace hribench::repro::detail
