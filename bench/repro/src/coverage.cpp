#include "hribench/repro/coverage.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hribench/io/files.h"
#include "hribench/plot/style.h"

namespace hribench::repro {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

double wrap_deg(double a) {
  a = std::fmod(a, 360.0);
  return a < 0.0 ? a + 360.0 : a;
}

}  // namespace

SensorCoverage::SensorCoverage(const sim::PlatformSpec& platform, const sim::SonarSpec& sonar,
                               double person_radius_m)
    : radius_m_(person_radius_m) {
  model_.platform = platform;
  model_.sonar = sonar;
  // geometry only: a reading is decided by the cone and the range limits
  model_.sonar.noise_sd_m = 0.0;
  model_.sonar.dropout_prob = 0.0;
  sim::HumanSpec person;
  person.radius_m = person_radius_m;
  model_.humans.emplace_back(person);
  state_ = sim::make_state(model_, 1);
}

unsigned SensorCoverage::seen_by(double bearing_deg, double clearance_m) {
  const double centre_m = model_.platform.base_radius_m + clearance_m + radius_m_;
  state_.humans[0] = centre_m * sim::unit(bearing_deg * kDegToRad);
  unsigned mask = 0;
  for (int k = 0; k < controller::kNumSensors; ++k) {
    if (sim::ping(model_, state_, k).range_m) mask |= 1u << k;
  }
  return mask;
}

int SensorCoverage::count(double bearing_deg, double clearance_m) {
  return std::popcount(seen_by(bearing_deg, clearance_m));
}

double SensorCoverage::boundary_deg(double seen_deg, double unseen_deg, double clearance_m) {
  while (std::abs(unseen_deg - seen_deg) > 1e-6) {
    const double mid = 0.5 * (seen_deg + unseen_deg);
    (seen_by(mid, clearance_m) ? seen_deg : unseen_deg) = mid;
  }
  return 0.5 * (seen_deg + unseen_deg);
}

CoverageRing SensorCoverage::ring(double clearance_m, double step_deg) {
  CoverageRing out;
  out.clearance_m = clearance_m;
  const int n = std::max(8, static_cast<int>(std::lround(360.0 / step_deg)));
  const double step = 360.0 / n;
  std::vector<bool> seen(n);
  for (int i = 0; i < n; ++i) seen[i] = seen_by(i * step, clearance_m) != 0;

  // walk the circle from a seen sample, so every gap has a start and an end
  int first_seen = -1;
  for (int i = 0; i < n && first_seen < 0; ++i) {
    if (seen[i]) first_seen = i;
  }
  if (first_seen < 0) {
    out.gaps.push_back({0.0, 360.0});
    out.largest_gap_deg = 360.0;
    return out;
  }
  double unseen_total = 0.0;
  for (int j = 0; j < n; ++j) {
    const int i = (first_seen + j) % n, next = (i + 1) % n;
    if (seen[i] && !seen[next]) {
      // a gap opens between samples i and next; find where it closes
      int k = next;
      while (!seen[(k + 1) % n]) k = (k + 1) % n;
      const double a = i * step;
      const double b = a + step;                        // first unseen sample
      const double c = a + step * (((k - i + n) % n));  // last unseen sample
      const double from = boundary_deg(a, b, clearance_m);
      const double to = boundary_deg(c + step, c, clearance_m);
      BearingGap gap{wrap_deg(from), to - from};
      unseen_total += gap.width_deg;
      out.largest_gap_deg = std::max(out.largest_gap_deg, gap.width_deg);
      out.gaps.push_back(gap);
    }
  }
  std::sort(out.gaps.begin(), out.gaps.end(),
            [](const BearingGap& x, const BearingGap& y) { return x.from_deg < y.from_deg; });
  out.covered_fraction = 1.0 - unseen_total / 360.0;
  return out;
}

double full_coverage_below_m(SensorCoverage& coverage, double max_clearance_m) {
  double best = 0.0;
  for (int mm = 0; mm <= std::lround(max_clearance_m * 1000.0); ++mm) {
    if (!coverage.ring(mm / 1000.0, 0.5).gaps.empty()) return best;
    best = mm / 1000.0;
  }
  return best;
}

nlohmann::ordered_json coverage_json(SensorCoverage& coverage, const CoverageRing& ring) {
  nlohmann::ordered_json j;
  const sim::WorldModel& m = coverage.model();
  j["radius_m"] = coverage.person_radius_m();
  j["clearance_m"] = ring.clearance_m;
  j["covered_fraction"] = ring.covered_fraction;
  j["largest_gap_deg"] = ring.largest_gap_deg;
  nlohmann::ordered_json gaps = nlohmann::ordered_json::array();
  for (const auto& g : ring.gaps) {
    gaps.push_back({{"from_deg", g.from_deg},
                    {"to_deg", wrap_deg(g.from_deg + g.width_deg)},
                    {"width_deg", g.width_deg}});
  }
  j["gaps"] = gaps;
  j["full_coverage_below_m"] = full_coverage_below_m(coverage);
  j["base_radius_m"] = m.platform.base_radius_m;
  j["ring_radius_m"] = m.sonar.ring_radius_m;
  j["cone_deg"] = m.sonar.cone_deg;
  j["max_range_m"] = m.sonar.max_range_m;
  std::vector<int> bearings(controller::kSensorBearingDeg,
                            controller::kSensorBearingDeg + controller::kNumSensors);
  j["sensor_bearings_deg"] = bearings;
  return j;
}

plot::FigureFiles draw_coverage_figure(const std::filesystem::path& stem, SensorCoverage& coverage,
                                       const CoverageRing& ring, double max_clearance_m) {
  const std::string name = stem.filename().string();
  const double base_m = coverage.model().platform.base_radius_m;
  const double r_m = coverage.person_radius_m();

  // the heat map: cells centred on a polar grid, written as pm3d scan lines (one per bearing)
  constexpr double kBearingStepDeg = 1.0;
  constexpr double kClearanceStepM = 0.01;
  const int nc = static_cast<int>(std::lround(max_clearance_m / kClearanceStepM));
  std::string grid =
      "# bearing_deg clearance_m x_m y_m sensors_seeing\n"
      "# x, y: the person's centre, robot frame (robot at the origin facing +x)\n";
  for (int b = 0; b <= 360; ++b) {
    const double bearing = b * kBearingStepDeg;
    for (int c = 0; c <= nc; ++c) {
      const double clearance = c * kClearanceStepM;
      const double rho = base_m + clearance + r_m;
      grid += fmt::format("{:.1f} {:.3f} {:.4f} {:.4f} {}\n", bearing, clearance,
                          rho * std::cos(bearing * kDegToRad), rho * std::sin(bearing * kDegToRad),
                          coverage.count(bearing, clearance));
    }
    grid += "\n";
  }
  io::write_file_atomic(stem.string() + "-grid.dat", grid);

  std::string fraction = "clearance_m,covered_fraction,largest_gap_deg\n";
  for (int c = 0; c <= nc; c += 2) {
    const CoverageRing rc = coverage.ring(c * kClearanceStepM, 0.5);
    fraction += fmt::format("{:.3f},{:.5f},{:.3f}\n", c * kClearanceStepM, rc.covered_fraction,
                            rc.largest_gap_deg);
  }
  io::write_file_atomic(stem.string() + "-ring.csv", fraction);

  // sensor numbers outside the map, on each sensor's axis
  const double rho_max = base_m + max_clearance_m + r_m;
  const double rmax = std::ceil((rho_max + 0.15) * 2.0) / 2.0;
  std::string sensors;
  for (int k = 0; k < controller::kNumSensors; ++k) {
    const double a = controller::kSensorBearingDeg[k] * kDegToRad;
    sensors += fmt::format(
        "set label {} 'S{}' at {:.4f},{:.4f} center front font ',11' tc rgb '{}'\n", k + 1, k + 1,
        (rho_max + 0.14) * std::cos(a), (rho_max + 0.14) * std::sin(a), plot::style::kBlack);
  }
  const double d_rho = base_m + ring.clearance_m + r_m;
  const std::string body = fmt::format(
      R"gp(# left: where the person's centre is seen, robot frame; right: coverage vs clearance
set multiplot
set lmargin at screen 0.08; set rmargin at screen 0.44
set bmargin at screen 0.13; set tmargin at screen 0.87
set view map
set size ratio -1
set pm3d map corners2color c1
set palette defined (0 '{light_grey}', 0.999 '{light_grey}', 1 '{pale_blue}', 1.999 '{pale_blue}', 2 '{mid_blue}', 3 '{navy}')
set cbrange [0:3]
set cbtics ('0' 0.5, '1' 1.5, '2' 2.5) scale 0
set cblabel 'sensors that see the person' offset 1.5,0
set colorbox vertical user origin 0.455, 0.2 size 0.015, 0.6
set xrange [-{rmax}:{rmax}]
set yrange [-{rmax}:{rmax}]
set xlabel "person's centre x, forward (m)"
set ylabel "person's centre y, left (m)"
set xtics 0.5
set ytics 0.5
set title sprintf('(a) person of radius %.2f m: who sees them', {r})
{sensors}set label 20 sprintf('%.2f m', {d}) at {d_rho}*cos(45*pi/180), {d_rho}*sin(45*pi/180) offset 0.6,0.6 front font ',10' tc rgb '{red}'
set object 1 circle at 0,0 size {base} front fs solid 1.0 border lc rgb '{black}' fc rgb '{white}' lw 1.5
set label 21 'robot' at 0,0 center front font ',9'
set parametric
set urange [0:2*pi]
splot '{name}-grid.dat' using 3:4:5 with pm3d notitle,       {d_rho}*cos(u), {d_rho}*sin(u), 0 with lines dt 2 lw 2 lc rgb '{red}' notitle
unset parametric
unset object 1
unset label
unset colorbox
unset view
# right: fraction of bearings covered at each clearance
set lmargin at screen 0.62; set rmargin at screen 0.97
set bmargin at screen 0.13; set tmargin at screen 0.87
set size noratio
set datafile separator ','
set xrange [0:{cmax}]
set yrange [0:1.05]
set xtics 0.25
set ytics 0.2
set xlabel 'clearance, rim to body (m)'
set ylabel 'fraction of bearings seen'
set grid
set title '(b) coverage of the circle at each clearance'
set key bottom right nobox width -4
set arrow 1 from {d},0 to {d},1.05 nohead dt 2 lw 2 lc rgb '{red}' back
set label 2 sprintf('%.2f m: %.1f %%, gaps %.1f°', {d}, 100*{frac}, {gap}) at {d},{frac} point pt 7 lc rgb '{red}' offset 0.8,-1.2 front
plot '{name}-ring.csv' using 'clearance_m':'covered_fraction' with lines lw 2 lc rgb '{mid_blue}' title 'seen by ≥ 1 sensor', \
     0.5 with lines dt 3 lw 1.5 lc rgb '{dark_grey}' title 'six 30° cones: 1/2 of the circle'
unset multiplot
)gp",
      fmt::arg("rmax", rmax), fmt::arg("r", r_m), fmt::arg("sensors", sensors),
      fmt::arg("base", base_m), fmt::arg("name", name), fmt::arg("d_rho", d_rho),
      fmt::arg("cmax", max_clearance_m), fmt::arg("d", ring.clearance_m),
      fmt::arg("frac", ring.covered_fraction), fmt::arg("gap", ring.largest_gap_deg),
      fmt::arg("light_grey", plot::style::kLightGrey),
      fmt::arg("pale_blue", plot::style::kPaleBlue), fmt::arg("mid_blue", plot::style::kMidBlue),
      fmt::arg("navy", plot::style::kNavy), fmt::arg("red", plot::style::kRed),
      fmt::arg("black", plot::style::kBlack), fmt::arg("white", plot::style::kWhite),
      fmt::arg("dark_grey", plot::style::kDarkGrey));
  return plot::draw_figure(stem, body, plot::FigureSize{1000, 500, 12});
}

}  // namespace hribench::repro
