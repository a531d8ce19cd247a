#include "hribench/repro/theory.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hribench/core/native_board.h"
#include "hribench/core/runner.h"
#include "hribench/io/files.h"
#include "hribench/plot/style.h"
#include "hribench/sim/sonar.h"

namespace hribench::repro {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kClearanceToleranceM = 0.005;  // quantisation of readings (3 mm) and mm math
constexpr double kTimeToleranceS = 0.02;        // trace and step grid, and the same quantisation

bool within(double x, double lo, double hi, double tol) {
  return x >= std::min(lo, hi) - tol && x <= std::max(lo, hi) + tol;
}

}  // namespace

ApproachModel approach_model(const core::Scenario& scenario) {
  const sim::SonarSpec& so = scenario.sensors;
  const core::FirmwareCosts& fw = core::kFirmwareCosts;
  auto us = [](int64_t t_us) { return static_cast<double>(t_us) * 1e-6; };
  ApproachModel m;
  // the algorithm's own threshold (the paper algorithms' parameter), not the scoring distance
  m.safe_distance_m = scenario.param("safe_distance_mm").value_or(500) / 1000.0;
  m.top_speed_mps = scenario.platform.top_speed_mps;
  m.spin_up_tau_s = scenario.platform.spin_up_tau_s;
  // a ping: setup and trigger, then the module senses; burst, round trip, range conversion
  const double echo_s = 2.0 * m.safe_distance_m / sim::speed_of_sound_mps(so.temperature_c);
  const double before_sense_s = us(fw.ping_setup_us) + so.trigger_s;
  const double after_sense_s = so.burst_s + echo_s + us(fw.ping_finish_echo_us);
  m.ping_s = before_sense_s + after_sense_s;
  const double silent_ping_s = before_sense_s + so.burst_s + so.no_echo_s + us(fw.ping_finish_us);
  m.sweep_s = m.ping_s + (controller::kNumSensors - 1) * silent_ping_s +
              us(fw.state_setup_us + fw.state_us) + us(fw.loop_us);
  // from the sense to the wheels: the rest of that ping, the state report, then base-first
  // the wheel command; arm-first the arm command, its report, the hold and a re-measure first
  const double report_s = us(fw.state_setup_us + fw.state_us);
  m.sense_to_base_s = after_sense_s + report_s + us(fw.wheels_setup_us);
  if (scenario.robot.algorithm == controller::AlgorithmId::kArmFirst) {
    m.sense_to_base_s += us(fw.arm_setup_us + fw.arm_us) + report_s +
                         scenario.param("arm_hold_ms").value_or(200) / 1000.0 + m.ping_s;
  }
  return m;
}

double base_escape_m(const ApproachModel& m, double u_s) {
  if (u_s <= 0.0) return 0.0;
  if (m.spin_up_tau_s <= 0.0) return m.top_speed_mps * u_s;
  return m.top_speed_mps * (u_s - m.spin_up_tau_s * (1.0 - std::exp(-u_s / m.spin_up_tau_s)));
}

double approach_clearance_m(const ApproachModel& m, double v_mps, double base_start_s, double s_s) {
  return m.safe_distance_m - v_mps * s_s + base_escape_m(m, s_s - base_start_s);
}

double min_clearance_m(const ApproachModel& m, double v_mps, double base_start_s) {
  const double v_top = m.top_speed_mps;
  if (v_mps >= v_top) return -INFINITY;
  const double s_star = m.spin_up_tau_s * std::log(v_top / (v_top - v_mps));
  return m.safe_distance_m - v_mps * (base_start_s + m.spin_up_tau_s) + (v_top - v_mps) * s_star;
}

std::optional<double> contact_after_s(const ApproachModel& m, double v_mps, double base_start_s) {
  if (v_mps <= 0.0) return std::nullopt;
  // bracket the first zero: up to the minimum for v < V, else double until negative
  double hi;
  if (v_mps < m.top_speed_mps) {
    if (min_clearance_m(m, v_mps, base_start_s) > 0.0) return std::nullopt;
    hi = base_start_s + m.spin_up_tau_s * std::log(m.top_speed_mps / (m.top_speed_mps - v_mps));
  } else {
    hi = std::max(1.0, base_start_s);
    while (approach_clearance_m(m, v_mps, base_start_s, hi) > 0.0 && hi < 1e6) hi *= 2.0;
  }
  double lo = 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-9; ++i) {
    const double mid = 0.5 * (lo + hi);
    (approach_clearance_m(m, v_mps, base_start_s, mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ApproachPrediction predict_head_on(const ApproachModel& m, double v_mps) {
  ApproachPrediction p;
  p.v_mps = v_mps;
  if (v_mps < m.top_speed_mps) {
    p.min_clearance_best_m = min_clearance_m(m, v_mps, m.base_start_min_s());
    p.min_clearance_worst_m = min_clearance_m(m, v_mps, m.base_start_max_s());
  }
  p.contact_best_s = contact_after_s(m, v_mps, m.base_start_min_s());
  p.contact_worst_s = contact_after_s(m, v_mps, m.base_start_max_s());
  return p;
}

core::Scenario head_on_scenario(controller::AlgorithmId algorithm, double v_mps,
                                double start_clearance_m, double duration_s) {
  core::Scenario s;
  s.name = fmt::format("head-on-{:.2f}", v_mps);
  s.duration_s = duration_s;
  s.robot.algorithm = algorithm;
  sim::HumanSpec h;
  const sim::Vec2 axis = sim::unit(controller::kSensorBearingDeg[0] * kDegToRad);
  h.start = (s.platform.base_radius_m + start_clearance_m + h.radius_m) * axis;
  sim::Leg leg;
  leg.target = -50.0 * axis;  // through the robot's centre and on: the robot flees along it
  leg.speed_mps = v_mps;
  h.path.push_back(leg);
  s.humans.push_back(h);
  return s;
}

std::vector<TheoryRow> compare_head_on(const core::Scenario& base,
                                       const std::vector<double>& speeds_mps, int phases) {
  std::vector<TheoryRow> rows;
  for (auto algorithm : {controller::AlgorithmId::kArmFirst, controller::AlgorithmId::kBaseFirst}) {
    for (double v : speeds_mps) {
      for (int i = 0; i < phases; ++i) {
        core::Scenario probe = base;
        probe.robot.algorithm = algorithm;
        const ApproachModel m = approach_model(probe);
        TheoryRow r;
        r.v_mps = v;
        r.algorithm = algorithm;
        r.phase = i;
        r.theory = predict_head_on(m, v);
        // start offsets spread the crossing over one sweep of the sensors
        r.start_clearance_m = m.safe_distance_m + 0.3 + v * m.sweep_s * i / phases;
        r.cross_s = (r.start_clearance_m - m.safe_distance_m) / v;
        const double after_s = r.theory.contact_worst_s ? *r.theory.contact_worst_s + 2.0 : 8.0;
        core::Scenario s = head_on_scenario(algorithm, v, r.start_clearance_m, r.cross_s + after_s);
        s.platform = base.platform;
        s.sensors = base.sensors;
        s.robot.params = base.robot.params;
        s.metrics = base.metrics;
        const core::RunOutput out = core::run_native(s, false);
        r.sim_min_clearance_m = out.summary.min_clearance_m;
        if (out.summary.first_contact_s)
          r.sim_contact_after_s = *out.summary.first_contact_s - r.cross_s;

        // agreement: the same outcome, inside the band
        if (r.theory.contact_best_s && r.theory.contact_worst_s) {
          r.agrees =
              r.sim_contact_after_s && within(*r.sim_contact_after_s, *r.theory.contact_best_s,
                                              *r.theory.contact_worst_s, kTimeToleranceS);
        } else if (r.theory.min_clearance_best_m && r.theory.min_clearance_worst_m) {
          r.agrees = !r.sim_contact_after_s &&
                     within(r.sim_min_clearance_m, *r.theory.min_clearance_worst_m,
                            *r.theory.min_clearance_best_m, kClearanceToleranceM);
        }
        rows.push_back(r);
      }
    }
  }
  return rows;
}

std::string theory_csv(const std::vector<TheoryRow>& rows) {
  auto opt = [](const std::optional<double>& x) { return x ? fmt::format("{:.4f}", *x) : ""; };
  std::string out =
      "v_mps,algorithm,phase,start_clearance_m,cross_s,sim_min_clearance_m,"
      "sim_contact_after_s,theory_min_clearance_best_m,theory_min_clearance_worst_m,"
      "theory_contact_best_s,theory_contact_worst_s,agrees\n";
  for (const auto& r : rows) {
    out +=
        fmt::format("{:.3f},{},{},{:.4f},{:.4f},{:.4f},{},{},{},{},{},{}\n", r.v_mps,
                    controller::algorithm_name(r.algorithm), r.phase, r.start_clearance_m,
                    r.cross_s, r.sim_min_clearance_m, opt(r.sim_contact_after_s),
                    opt(r.theory.min_clearance_best_m), opt(r.theory.min_clearance_worst_m),
                    opt(r.theory.contact_best_s), opt(r.theory.contact_worst_s), r.agrees ? 1 : 0);
  }
  return out;
}

plot::FigureFiles draw_theory_figure(const std::filesystem::path& stem,
                                     const std::string& rows_file, const core::Scenario& base,
                                     double max_speed_mps) {
  const std::string name = stem.filename().string();
  core::Scenario arm = base, bas = base;
  arm.robot.algorithm = controller::AlgorithmId::kArmFirst;
  bas.robot.algorithm = controller::AlgorithmId::kBaseFirst;
  const ApproachModel ma = approach_model(arm), mb = approach_model(bas);
  const double v_top = ma.top_speed_mps;

  // the model on a fine grid: clearance below V, time to contact above
  auto opt = [](const std::optional<double>& x) { return x ? fmt::format("{:.5f}", *x) : ""; };
  std::string curve =
      "v_mps,arm_clear_best_m,arm_clear_worst_m,base_clear_best_m,base_clear_worst_m,"
      "arm_contact_best_s,arm_contact_worst_s,base_contact_best_s,base_contact_worst_s\n";
  // a fine grid, plus a speed just below V so the clearance band reaches its end
  std::vector<double> speeds;
  for (int i = 1; i <= 400; ++i) speeds.push_back(max_speed_mps * i / 400.0);
  speeds.push_back(v_top * (1.0 - 1e-6));
  std::sort(speeds.begin(), speeds.end());
  for (double v : speeds) {
    const ApproachPrediction a = predict_head_on(ma, v), b = predict_head_on(mb, v);
    curve += fmt::format("{:.5f},{},{},{},{},{},{},{},{}\n", v, opt(a.min_clearance_best_m),
                         opt(a.min_clearance_worst_m), opt(b.min_clearance_best_m),
                         opt(b.min_clearance_worst_m), opt(a.contact_best_s),
                         opt(a.contact_worst_s), opt(b.contact_best_s), opt(b.contact_worst_s));
  }
  io::write_file_atomic(stem.string() + "-curve.csv", curve);
  // panel (a) down to the lowest clearance either band reaches (just below V), in 5 cm
  const double v_edge = v_top * (1.0 - 1e-6);
  const double lowest = std::min(min_clearance_m(ma, v_edge, ma.base_start_max_s()),
                                 min_clearance_m(mb, v_edge, mb.base_start_max_s()));
  const double y_lo = std::max(0.0, std::floor((lowest - 0.02) * 20.0) / 20.0);

  const std::string body = fmt::format(
      R"(set datafile separator ','
set datafile missing ''
VTOP = {vtop}
armc = '{red}'; basec = '{blue}'
set multiplot layout 1,2 margins 0.09, 0.98, 0.14, 0.8 spacing 0.09 title 'Head-on approach: the model (bands: earliest to latest detection) beside simulated runs' font ',13'
set grid
set style fill transparent solid 0.25 noborder
# (a) clearance kept
set title '(a) person slower than the base: clearance kept'
set xlabel 'person speed v (m/s)'
set ylabel 'minimum clearance (m)'
set xlabel sprintf('person speed v (m/s); V = %.4f m/s, the base top speed', VTOP)
set xrange [0:VTOP*1.05]
set yrange [{ylo}:{d}+0.01]
set xtics 0.05
set arrow 1 from VTOP, graph 0 to VTOP, graph 1 nohead dt 2 lc rgb '{dark_grey}'
set label 1 'V' at VTOP, graph 1 offset 0,0.6 center tc rgb '{dark_grey}'
set key at graph 0.02, graph 0.14 left bottom box opaque font ',10'
plot '{name}-curve.csv' using 'v_mps':'arm_clear_worst_m':'arm_clear_best_m' with filledcurves lc rgb armc title 'theory, arm-first', \
     '' using 'v_mps':'base_clear_worst_m':'base_clear_best_m' with filledcurves lc rgb basec title 'theory, base-first', \
     '{rows}' using (strcol('algorithm') eq 'arm-first' && column('v_mps') < VTOP ? column('v_mps') : NaN):'sim_min_clearance_m' with points pt 9 ps 1.1 lc rgb armc title 'simulated, arm-first', \
     '' using (strcol('algorithm') eq 'base-first' && column('v_mps') < VTOP ? column('v_mps') : NaN):'sim_min_clearance_m' with points pt 7 ps 0.9 lc rgb basec title 'simulated, base-first'
unset arrow 1
unset label 1
# (b) time to contact
set title '(b) person faster than the base: time to contact'
set xlabel 'person speed v (m/s)'
set ylabel 'from intrusion to contact (s)'
set xrange [VTOP:{vmax}]
set xtics 0.2
set logscale y
set yrange [0.3:60]
set ytics (0.3, 1, 3, 10, 30)
set key default
set key top right box opaque font ',10'
plot '{name}-curve.csv' using 'v_mps':'arm_contact_best_s':'arm_contact_worst_s' with filledcurves lc rgb armc title 'theory, arm-first', \
     '' using 'v_mps':'base_contact_best_s':'base_contact_worst_s' with filledcurves lc rgb basec title 'theory, base-first', \
     '{rows}' using (strcol('algorithm') eq 'arm-first' ? column('v_mps') : NaN):'sim_contact_after_s' with points pt 9 ps 1.1 lc rgb armc title 'simulated, arm-first', \
     '' using (strcol('algorithm') eq 'base-first' ? column('v_mps') : NaN):'sim_contact_after_s' with points pt 7 ps 0.9 lc rgb basec title 'simulated, base-first'
unset multiplot
)",
      fmt::arg("vtop", v_top), fmt::arg("d", ma.safe_distance_m), fmt::arg("name", name),
      fmt::arg("rows", rows_file), fmt::arg("vmax", max_speed_mps), fmt::arg("ylo", y_lo),
      fmt::arg("red", plot::style::kRed), fmt::arg("blue", plot::style::kBlue),
      fmt::arg("dark_grey", plot::style::kDarkGrey));
  return plot::draw_figure(stem, body, plot::FigureSize{1000, 460, 12});
}

TheoryReport write_theory_comparison(const std::filesystem::path& dir, const core::Scenario& base,
                                     int phases) {
  TheoryReport r;
  r.rows = compare_head_on(base, kTheorySpeedsMps, phases);
  for (const TheoryRow& row : r.rows) r.agreeing += row.agrees ? 1 : 0;
  std::filesystem::create_directories(dir);
  r.csv = dir / "theory.csv";
  io::write_file_atomic(r.csv, theory_csv(r.rows));
  r.figure = draw_theory_figure(dir / "theory", "theory.csv", base, kTheorySpeedsMps.back());
  return r;
}

}  // namespace hribench::repro
