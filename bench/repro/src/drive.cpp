#include "hribench/repro/drive.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hribench/io/files.h"
#include "hribench/plot/style.h"
#include "hribench/sim/world.h"

namespace hribench::repro {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace

// Table III of the paper: test number, drive time (ms), distance travelled (cm). The rows
// come from data/paper-table3.csv, the one copy of the table, at configure time.
constexpr PaperTable3Row kPaperTable3Rows[] = {
#include "paper_table3_rows.inc"
};
const std::span<const PaperTable3Row> kPaperTable3 = kPaperTable3Rows;

std::optional<controller::Primitive> find_primitive(std::string_view name) {
  for (uint8_t i = 0; i < controller::kNumPrimitives; ++i) {
    if (name == controller::kPrimitives[i].name) return static_cast<controller::Primitive>(i);
  }
  return std::nullopt;
}

std::string primitive_names() {
  std::string out;
  for (const auto& row : controller::kPrimitives)
    out += (out.empty() ? "" : ", ") + std::string(row.name);
  return out;
}

DriveResult drive_primitive(const sim::PlatformSpec& platform, controller::Primitive p,
                            double drive_s) {
  sim::WorldModel model;
  model.platform = platform;
  sim::WorldState state = sim::make_state(model, 1);
  int8_t drive[controller::kNumWheels];
  controller::primitive_drive(p, drive);
  for (int i = 0; i < controller::kNumWheels; ++i) state.drive[i] = drive[i];
  sim::advance(model, state, std::llround(drive_s * 1e6));

  // stop, and let the wheels come to rest (at once with the default braking L293D)
  state.drive = {0, 0, 0};
  DriveResult r;
  r.drive_s = drive_s;
  constexpr int64_t kCoastStepUs = 1000;
  constexpr int64_t kCoastLimitUs = 60'000'000;
  int64_t coast_us = 0;
  while (!state.wheel_mps.isZero() && coast_us < kCoastLimitUs) {
    sim::advance(model, state, kCoastStepUs);
    coast_us += kCoastStepUs;
  }
  r.coast_s = static_cast<double>(coast_us) * 1e-6;
  r.displacement_m = state.position - model.robot_start;
  r.distance_m = r.displacement_m.norm();
  const double heading = std::atan2(r.displacement_m.y(), r.displacement_m.x()) * kRadToDeg;
  r.heading_deg = r.distance_m > 0.0 ? std::fmod(heading + 360.0, 360.0) : 0.0;
  r.rotation_deg = state.heading_rad * kRadToDeg;
  return r;
}

std::vector<Table3Result> reproduce_table3(const sim::PlatformSpec& platform,
                                           controller::Primitive p) {
  std::vector<Table3Result> out;
  for (const auto& row : kPaperTable3) {
    Table3Result r;
    r.test = row.test;
    r.dt_ms = row.dt_ms;
    r.paper_dd_cm = row.dd_cm;
    r.sim_dd_cm = drive_primitive(platform, p, row.dt_ms / 1000.0).distance_m * 100.0;
    r.diff_cm = r.sim_dd_cm - r.paper_dd_cm;
    out.push_back(r);
  }
  return out;
}

std::string table3_csv(const std::vector<Table3Result>& rows) {
  std::string out = "test,dt_ms,paper_dd_cm,sim_dd_cm,diff_cm\n";
  for (const auto& r : rows) {
    out += fmt::format("{},{:.0f},{:.1f},{:.2f},{:.2f}\n", r.test, r.dt_ms, r.paper_dd_cm,
                       r.sim_dd_cm, r.diff_cm);
  }
  return out;
}

plot::FigureFiles draw_table3_figure(const std::filesystem::path& stem,
                                     const std::string& table3_file,
                                     const sim::PlatformSpec& platform, controller::Primitive p) {
  const std::string name = stem.filename().string();
  // the simulated curve, every 100 ms of drive time up to 6 s
  std::string curve = "dt_ms,sim_dd_cm\n";
  for (int dt_ms = 0; dt_ms <= 6000; dt_ms += 100) {
    curve += fmt::format("{},{:.3f}\n", dt_ms,
                         drive_primitive(platform, p, dt_ms / 1000.0).distance_m * 100.0);
  }
  io::write_file_atomic(stem.string() + "-curve.csv", curve);

  const std::string body = fmt::format(
      R"(set datafile separator ','
set multiplot
# distance against drive time
set origin 0, 0.34
set size 1, 0.66
{side_margins}
set xrange [0:6000]
set yrange [0:130]
set format x ''
set ylabel 'distance travelled (cm)'
set grid
set key top left box opaque font ',10'
set title 'Table III: paper (real robot) and simulation, primitive {prim}'
plot '{name}-curve.csv' using 'dt_ms':'sim_dd_cm' with lines lw 2 lc rgb '{blue}' \
       title sprintf('simulation: v = %.4f m/s, τ = %.0f ms', {v}, {tau_ms}), \
     '{table}' using 'dt_ms':'paper_dd_cm' with points pt 6 ps 1.3 lw 1.5 lc rgb '{red}' \
       title 'paper, Table III', \
     '' using 'dt_ms':'sim_dd_cm' with points pt 7 ps 0.6 lc rgb '{blue}' \
       title 'simulation at the paper''s Δt'
# difference
set origin 0, 0
set size 1, 0.36
unset title
set format x '%g'
set xlabel 'drive time Δt (ms)'
set ylabel 'sim − paper (cm)'
set yrange [-2:2]
set ytics 1
set key bottom right box opaque
set style fill transparent solid 0.15 noborder
plot '+' using 1:(-1.5):(1.5) with filledcurves lc rgb '{green}' title '±1.5 cm', \
     0 with lines lc rgb '{grey}' notitle, \
     '{table}' using 'dt_ms':'diff_cm' with points pt 7 ps 1 lc rgb '{red}' notitle
unset multiplot
)",
      fmt::arg("name", name), fmt::arg("table", table3_file),
      fmt::arg("prim", controller::kPrimitives[static_cast<uint8_t>(p)].name),
      fmt::arg("v", platform.top_speed_mps), fmt::arg("tau_ms", platform.spin_up_tau_s * 1000.0),
      fmt::arg("blue", plot::style::kBlue), fmt::arg("red", plot::style::kRed),
      fmt::arg("green", plot::style::kGreen), fmt::arg("grey", plot::style::kGrey),
      fmt::arg("side_margins", plot::style::kStackedSideMargins));
  return plot::draw_figure(stem, body, plot::FigureSize{640, 560, 11});
}

}  // namespace hribench::repro
