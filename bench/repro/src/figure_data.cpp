#include "hribench/repro/figure_data.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "hribench/controller/platform.h"
#include "hribench/core/run_dir_reader.h"
#include "hribench/io/files.h"
#include "run_view.h"

namespace hribench::repro {
namespace {

using detail::Box2;
using detail::Circle;
using detail::kCircleLabelM;
using detail::TraceView;

constexpr double kDegToRad = std::numbers::pi / 180.0;
// markers closer than this to the previous one share its label ("5–10" for a wait)
constexpr double kSameSpotM = 0.03;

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

// The summary.json values the figures use (each required, of its type; a recording without
// a track leaves min_clearance_m and contacts null), into `run`.
void take_summary(const nlohmann::ordered_json& j, const std::string& source, FigureRun& run) {
  auto field = [&](const char* key, auto& value) {
    const auto it = j.find(key);
    if (it == j.end()) throw core::RunDirError(source, 0, 0, fmt::format("no key \"{}\"", key));
    try {
      it->get_to(value);
    } catch (const nlohmann::ordered_json::exception&) {
      throw core::RunDirError(source, 0, 0, fmt::format("key \"{}\" has the wrong type", key));
    }
  };
  field("scenario", run.scenario);
  field("algorithm", run.algorithm);
  field("safe_distance_m", run.safe_distance_m);
  const bool unknown = j.contains("min_clearance_m") && j["min_clearance_m"].is_null() &&
                       j.contains("contacts") && j["contacts"].is_null();
  if (unknown) {
    run.min_clearance_m = std::numeric_limits<double>::quiet_NaN();
    run.contacts = 0;
  } else {
    field("min_clearance_m", run.min_clearance_m);
    field("contacts", run.contacts);
  }
  if (j.contains("pose")) field("pose", run.pose);
}

}  // namespace

FigureRun figure_run(const core::RunOutput& run) {
  if (run.trace.empty()) {
    throw std::invalid_argument("run figures need a traced run (core::run_native(scenario, true))");
  }
  FigureRun f;
  f.scenario = run.scenario;
  f.algorithm = run.algorithm;
  f.safe_distance_m = run.safe_distance_m;
  f.min_clearance_m = run.summary.min_clearance_m;
  f.contacts = run.summary.contacts;
  if (!run.events.empty()) f.first_reaction_us = run.events.front().t_us;
  f.trace.reserve(run.trace.size());
  for (const core::TraceRow& r : run.trace) f.trace.push_back(core::as_printed(r));
  return f;
}

FigureRun read_figure_run(const std::filesystem::path& run_dir) {
  core::RunDirFiles files = core::read_run_dir(run_dir);
  FigureRun f;
  take_summary(files.summary, (run_dir / "summary.json").string(), f);
  f.trace = std::move(files.trace);
  // a recording without a track leaves every person field empty
  f.people_known = std::any_of(f.trace.begin(), f.trace.end(), [](const core::TraceRow& r) {
    return std::any_of(r.people_m.begin(), r.people_m.end(),
                       [](const sim::Vec2& h) { return !std::isnan(h.x()); });
  });
  // events.csv prints times to the microsecond, which is what a run keeps
  if (!files.events.empty()) f.first_reaction_us = std::llround(files.events.front().t_s * 1e6);
  return f;
}

RunFigureData write_run_figure_data(const std::filesystem::path& run_dir,
                                    const core::Scenario& scenario, const FigureRun& run,
                                    const RunFigureOptions& options) {
  const TraceView v(run, scenario.humans.size());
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
  for (size_t k = 0; run.people_known && k < v.hx_m.size(); ++k) {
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

  if (run.first_reaction_us)
    out.first_reaction_s = static_cast<double>(*run.first_reaction_us) * 1e-6;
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

}  // namespace hribench::repro
