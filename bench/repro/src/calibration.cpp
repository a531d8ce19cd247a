#include "hribench/repro/calibration.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "hribench/core/csv.h"
#include "hribench/core/plausible_ranges.h"
#include "hribench/io/files.h"
#include "hribench/plot/style.h"

namespace hribench::repro {
namespace {

// The goodness of fit of measured distances `b` with residuals `r` (b minus the fit), into
// a SpeedFit or DutyFit: the residuals, their rms and largest magnitude, and R^2 (1 when
// every distance is the same, which leaves nothing to explain).
template <typename Fit>
void set_residual_stats(const Eigen::VectorXd& b, const Eigen::VectorXd& r, Fit& f) {
  f.residuals_cm.assign(r.data(), r.data() + r.size());
  f.rms_residual_cm = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
  f.max_abs_residual_cm = r.cwiseAbs().maxCoeff();
  const double ss_tot = (b.array() - b.mean()).square().sum();
  f.r_squared = ss_tot > 0.0 ? 1.0 - r.squaredNorm() / ss_tot : 1.0;
}

// Why a fit's top speed (m/s) or start-up lag (ms, either sign) is no robot's, as the
// scenario keys the fit becomes against the ranges `run` checks them with, or "" when both
// are plausible; `units_hint` ends the message (which units the table should be in).
std::string implausible_top_speed_or_lag(double top_speed_mps, double lag_ms,
                                         const std::string& units_hint) {
  // fitted numbers to 6 digits: 50000, not 50000.00000000004
  const std::string top =
      core::out_of_range("top_speed_mps", top_speed_mps, fmt::format("{:.6g}", top_speed_mps),
                         core::plausible::kTopSpeedMps);
  if (!top.empty()) return fmt::format("the fit is no robot's: {}{}", top, units_hint);
  // a negative lag clamps to 0 in the platform, but a large one is as implausible
  const double lag_s = std::abs(lag_ms) / 1000.0;
  const std::string lag =
      core::out_of_range("spin_up_tau_s (the fitted lag |t0|)", lag_s, fmt::format("{:.6g}", lag_s),
                         core::plausible::kMotorTauS);
  if (!lag.empty()) return fmt::format("the fit is no robot's: {}{}", lag, units_hint);
  return {};
}

}  // namespace

std::vector<SpeedSample> read_speed_table(const std::string& path) {
  const core::CsvTable table = core::read_csv_file(path);
  const std::string why = "needed to fit the speed (columns dt_ms, dd_cm; others are ignored)";
  const size_t dt_col = table.require("dt_ms", why);
  const size_t dd_col = table.require("dd_cm", why);
  // optional: the drive of each run, to fit the motor deadband (fit_duty)
  const std::optional<size_t> duty_col = table.find("duty_pct");
  std::vector<SpeedSample> out;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    SpeedSample s{table.number(i, dt_col), table.number(i, dd_col), table.lines[i], std::nullopt};
    if (duty_col) {
      s.duty_pct = table.number(i, *duty_col);
      if (!(*s.duty_pct > 0.0 && *s.duty_pct <= 100.0)) {
        throw core::CsvError(
            path, s.line, table.columns[i][*duty_col],
            fmt::format("duty_pct must be in (0, 100] (percent of full drive), got {}",
                        *s.duty_pct));
      }
    }
    if (s.dt_ms <= 0.0) {
      throw core::CsvError(path, s.line, table.columns[i][dt_col],
                           fmt::format("dt_ms must be > 0, got {}", s.dt_ms));
    }
    if (s.dd_cm < 0.0) {
      throw core::CsvError(path, s.line, table.columns[i][dd_col],
                           fmt::format("dd_cm must be >= 0, got {}", s.dd_cm));
    }
    out.push_back(s);
  }
  if (out.size() < 2) {
    throw core::CsvError(
        path, 0, 0,
        fmt::format("need at least two rows of data to fit a line, found {}", out.size()));
  }
  const auto [lo, hi] = std::minmax_element(
      out.begin(), out.end(), [](const auto& a, const auto& b) { return a.dt_ms < b.dt_ms; });
  if (lo->dt_ms == hi->dt_ms) {
    throw core::CsvError(path, 0, 0,
                         fmt::format("every row has dt_ms = {}: need two different drive times to "
                                     "separate speed from lag",
                                     lo->dt_ms));
  }
  return out;
}

SpeedFit fit_speed(const std::vector<SpeedSample>& samples) {
  SpeedFit f;
  f.n = static_cast<int>(samples.size());
  Eigen::MatrixXd a(f.n, 2);
  Eigen::VectorXd b(f.n);
  double ratio_sum = 0.0;
  for (int i = 0; i < f.n; ++i) {
    a(i, 0) = samples[i].dt_ms;
    a(i, 1) = 1.0;
    b(i) = samples[i].dd_cm;
    ratio_sum += samples[i].dd_cm / samples[i].dt_ms;
  }
  const Eigen::Vector2d x = a.colPivHouseholderQr().solve(b);
  f.speed_cm_per_ms = x(0);
  f.intercept_cm = x(1);
  f.lag_ms = f.speed_cm_per_ms != 0.0 ? -f.intercept_cm / f.speed_cm_per_ms : 0.0;
  f.mean_ratio_cm_per_ms = ratio_sum / f.n;

  // residuals and goodness of fit
  set_residual_stats(b, b - a * x, f);
  return f;
}

std::string implausible_fit(const SpeedFit& fit) {
  const std::pair<const char*, double> numbers[] = {
      {"speed", fit.speed_cm_per_ms},
      {"intercept", fit.intercept_cm},
      {"lag", fit.lag_ms},
      {"mean ratio", fit.mean_ratio_cm_per_ms},
      {"rms residual", fit.rms_residual_cm},
      {"largest residual", fit.max_abs_residual_cm},
      {"R^2", fit.r_squared},
  };
  for (const auto& [name, v] : numbers) {
    if (!std::isfinite(v)) {
      return fmt::format(
          "the fitted {} is {}: the table's numbers are too large or too close "
          "together to fit a line",
          name, v);
    }
  }
  if (!(fit.speed_cm_per_ms > 0.0)) {
    return fmt::format("the fitted speed is {:.5f} cm/ms: distance must grow with drive time",
                       fit.speed_cm_per_ms);
  }
  return implausible_top_speed_or_lag(
      fit.top_speed_mps(), fit.lag_ms,
      "; check the units (dt_ms in milliseconds, dd_cm in centimetres)");
}

double DutyFit::distance_cm(double duty_pct, double dt_ms) const {
  if (duty_pct <= deadband_pct) return 0.0;
  return slope_cm_per_ms_per_pct * (duty_pct - deadband_pct) * (dt_ms - lag_ms);
}

DutyFit fit_duty(const std::vector<SpeedSample>& samples, const std::string& path) {
  DutyFit f;
  std::vector<const SpeedSample*> moved;
  for (const SpeedSample& s : samples) {
    if (s.dd_cm > 0.0) {
      moved.push_back(&s);
    } else {
      ++f.stalled;
      f.max_stalled_duty_pct = std::max(f.max_stalled_duty_pct, s.duty_pct.value_or(100.0));
    }
  }
  f.n = static_cast<int>(moved.size());
  // d = a u t + b u + c t + e over the runs that moved
  Eigen::MatrixXd a(f.n, 4);
  Eigen::VectorXd b(f.n);
  for (int i = 0; i < f.n; ++i) {
    const double u = moved[i]->duty_pct.value_or(100.0), t = moved[i]->dt_ms;
    a.row(i) << u * t, u, t, 1.0;
    b(i) = moved[i]->dd_cm;
  }
  const auto qr = a.colPivHouseholderQr();
  if (f.n < 4 || qr.rank() < 4) {
    throw core::CsvError(
        path, 0, 0,
        fmt::format("the {} run(s) that moved (dd_cm > 0) cannot separate deadband, slope and "
                    "lag: drive at two or more duty_pct values, each for two or more drive "
                    "times (dt_ms)",
                    f.n));
  }
  const Eigen::Vector4d x = qr.solve(b);
  f.slope_cm_per_ms_per_pct = x(0);
  f.lag_ms = x(0) != 0.0 ? -x(1) / x(0) : 0.0;
  f.deadband_pct = x(0) != 0.0 ? -x(2) / x(0) : 0.0;

  // residuals against the model itself, d = k (u - D) (t - t0), and goodness of fit
  Eigen::VectorXd r(f.n);
  for (int i = 0; i < f.n; ++i) {
    r(i) = b(i) - f.distance_cm(moved[i]->duty_pct.value_or(100.0), moved[i]->dt_ms);
  }
  set_residual_stats(b, r, f);
  return f;
}

std::string implausible_duty_fit(const DutyFit& fit) {
  const std::pair<const char*, double> numbers[] = {
      {"slope", fit.slope_cm_per_ms_per_pct}, {"deadband", fit.deadband_pct}, {"lag", fit.lag_ms},
      {"rms residual", fit.rms_residual_cm},  {"R^2", fit.r_squared},
  };
  for (const auto& [name, v] : numbers) {
    if (!std::isfinite(v)) {
      return fmt::format("the fitted {} is {}: the table's numbers cannot be fitted", name, v);
    }
  }
  if (!(fit.slope_cm_per_ms_per_pct > 0.0)) {
    return fmt::format(
        "the fitted slope is {:.6g} cm/ms per %: distance must grow with duty_pct and with "
        "drive time",
        fit.slope_cm_per_ms_per_pct);
  }
  const std::string units =
      "; check the units (duty_pct in percent of full drive, dt_ms in milliseconds, dd_cm in "
      "centimetres)";
  const std::string deadband = core::out_of_range("motor_deadband_pct", fit.motor_deadband_pct(),
                                                  fmt::format("{:.6g}", fit.deadband_pct),
                                                  core::plausible::kMotorDeadbandPct);
  if (!deadband.empty()) return fmt::format("the fit is no robot's: {}{}", deadband, units);
  return implausible_top_speed_or_lag(fit.top_speed_mps(), fit.lag_ms, units);
}

nlohmann::ordered_json duty_fit_json(const DutyFit& fit) {
  nlohmann::ordered_json j;
  j["n"] = fit.n;
  j["stalled"] = fit.stalled;
  j["max_stalled_duty_pct"] = fit.max_stalled_duty_pct;
  j["slope_cm_per_ms_per_pct"] = fit.slope_cm_per_ms_per_pct;
  j["deadband_pct"] = fit.deadband_pct;
  j["lag_ms"] = fit.lag_ms;
  j["full_speed_cm_per_ms"] = fit.full_speed_cm_per_ms();
  j["rms_residual_cm"] = fit.rms_residual_cm;
  j["max_abs_residual_cm"] = fit.max_abs_residual_cm;
  j["r_squared"] = fit.r_squared;
  j["residuals_cm"] = fit.residuals_cm;
  j["platform"] = {{"top_speed_mps", fit.top_speed_mps()},
                   {"spin_up_tau_s", fit.spin_up_tau_s()},
                   {"motor_deadband_pct", fit.motor_deadband_pct()}};
  return j;
}

std::string platform_yaml(const DutyFit& fit) {
  return fmt::format(
      "platform:\n"
      "  top_speed_mps: {:.4f}   # k (100 - D), {:.5f} cm/ms at full drive\n"
      "  spin_up_tau_s: {:.4f}   # the common lag t0, {:.1f} ms{}\n"
      "  motor_deadband_pct: {:.1f}   # D = -c / a{}\n",
      fit.top_speed_mps(), fit.full_speed_cm_per_ms(), fit.spin_up_tau_s(), fit.lag_ms,
      fit.lag_ms < 0.0 ? " (negative: clamped to 0)" : "", fit.motor_deadband_pct(),
      fit.deadband_pct < 0.0 ? " (negative: clamped to 0)" : "");
}

plot::FigureFiles draw_duty_figure(const std::filesystem::path& stem,
                                   const std::vector<SpeedSample>& samples, const DutyFit& fit) {
  const std::string name = stem.filename().string();
  std::string data = "duty_pct,dt_ms,dd_cm,speed_cm_per_ms\n";
  double speed_max = fit.full_speed_cm_per_ms();
  for (const SpeedSample& s : samples) {
    // each run's own speed, its distance over the time it drove past the common lag
    const double driven_ms = s.dt_ms - fit.lag_ms;
    const double speed = driven_ms > 0.0 ? s.dd_cm / driven_ms : 0.0;
    data += fmt::format("{},{},{},{:.6f}\n", s.duty_pct.value_or(100.0), s.dt_ms, s.dd_cm, speed);
    speed_max = std::max(speed_max, speed);
  }
  std::filesystem::create_directories(stem.parent_path().empty() ? "." : stem.parent_path());
  io::write_file_atomic(stem.string() + "-data.csv", data);
  const std::string body = fmt::format(
      R"(set datafile separator ','
k = {k}; D = {d}
set xrange [0:100]
set yrange [0:{ymax}]
set xlabel 'drive (duty, % of full)'
set ylabel 'base speed (cm/ms)'
set grid
set key top left box opaque font ',10'
set title sprintf('Motor model from {n} runs: deadband %.1f %%, %.6f cm/ms per %%', D, k)
set samples 501
plot (x <= D ? 0 : k*(x - D)) with lines lw 2 lc rgb '{blue}' title 'fit: 0, then k (duty − D)', \
     '{name}-data.csv' using 'duty_pct':'speed_cm_per_ms' with points pt 7 ps 1 lc rgb '{red}' \
       title 'runs: dd / (dt − t0)'
)",
      fmt::arg("k", fit.slope_cm_per_ms_per_pct), fmt::arg("d", fit.deadband_pct),
      fmt::arg("ymax", speed_max * 1.15), fmt::arg("n", fit.n + fit.stalled),
      fmt::arg("name", name), fmt::arg("blue", plot::style::kBlue),
      fmt::arg("red", plot::style::kRed));
  return plot::draw_figure(stem, body, plot::FigureSize{640, 480, 11});
}

nlohmann::ordered_json speed_fit_json(const SpeedFit& fit) {
  nlohmann::ordered_json j;
  j["speed_cm_per_ms"] = fit.speed_cm_per_ms;
  j["intercept_cm"] = fit.intercept_cm;
  j["lag_ms"] = fit.lag_ms;
  j["mean_ratio_cm_per_ms"] = fit.mean_ratio_cm_per_ms;
  j["rms_residual_cm"] = fit.rms_residual_cm;
  j["n"] = fit.n;
  j["max_abs_residual_cm"] = fit.max_abs_residual_cm;
  j["r_squared"] = fit.r_squared;
  j["residuals_cm"] = fit.residuals_cm;
  j["platform"] = {{"top_speed_mps", fit.top_speed_mps()}, {"spin_up_tau_s", fit.spin_up_tau_s()}};
  return j;
}

std::string platform_yaml(const SpeedFit& fit) {
  return fmt::format(
      "platform:\n"
      "  top_speed_mps: {:.4f}   # least-squares slope, {:.5f} cm/ms\n"
      "  spin_up_tau_s: {:.4f}   # lag = -intercept / slope, {:.1f} ms{}\n",
      fit.top_speed_mps(), fit.speed_cm_per_ms, fit.spin_up_tau_s(), fit.lag_ms,
      fit.lag_ms < 0.0 ? " (negative: clamped to 0)" : "");
}

plot::FigureFiles draw_calibration_figure(const std::filesystem::path& stem,
                                          const std::vector<SpeedSample>& samples,
                                          const SpeedFit& fit) {
  const std::string name = stem.filename().string();
  std::string data = "dt_ms,dd_cm,fit_cm,residual_cm\n";
  double dt_max = 0.0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    data += fmt::format("{},{},{:.4f},{:.4f}\n", s.dt_ms, s.dd_cm,
                        fit.speed_cm_per_ms * s.dt_ms + fit.intercept_cm, fit.residuals_cm[i]);
    dt_max = std::max(dt_max, s.dt_ms);
  }
  std::filesystem::create_directories(stem.parent_path().empty() ? "." : stem.parent_path());
  io::write_file_atomic(stem.string() + "-data.csv", data);

  const double x_max = dt_max * 1.08;
  const double r_max = std::max(0.5, fit.max_abs_residual_cm * 1.3);
  const std::string body = fmt::format(
      R"(set datafile separator ','
v = {v}; b = {b}; m = {m}
set multiplot
# data and fits
set origin 0, 0.34
set size 1, 0.66
{side_margins}
set xrange [0:{xmax}]
set yrange [0:*]
set format x ''
set ylabel 'distance travelled (cm)'
set grid
set key top left box opaque font ',10'
set title 'Base speed from drive time: {n} runs'
plot v*x + b with lines lw 2 lc rgb '{blue}' \
       title sprintf('least squares: %.5f cm/ms × (Δt − %.0f ms)', v, -b/v), \
     m*x with lines dt 2 lw 1.5 lc rgb '{grey}' \
       title sprintf('mean of ratios: %.4f cm/ms × Δt', m), \
     '{name}-data.csv' using 'dt_ms':'dd_cm' with points pt 7 ps 1 lc rgb '{red}' \
       title 'measured'
# residuals
set origin 0, 0
set size 1, 0.36
unset title
set format x '%g'
set xlabel 'drive time Δt (ms)'
set ylabel 'measured − fit (cm)'
set yrange [-{rmax}:{rmax}]
set ytics {rstep}
set key off
plot 0 with lines lc rgb '{blue}' notitle, \
     '{name}-data.csv' using 'dt_ms':'residual_cm' with impulses lw 2 lc rgb '{red}' notitle, \
     '' using 'dt_ms':'residual_cm' with points pt 7 ps 1 lc rgb '{red}' notitle
unset multiplot
)",
      fmt::arg("v", fit.speed_cm_per_ms), fmt::arg("b", fit.intercept_cm),
      fmt::arg("m", fit.mean_ratio_cm_per_ms), fmt::arg("xmax", x_max), fmt::arg("n", fit.n),
      fmt::arg("name", name), fmt::arg("rmax", r_max), fmt::arg("rstep", r_max > 2.0 ? 1.0 : 0.5),
      fmt::arg("blue", plot::style::kBlue), fmt::arg("grey", plot::style::kGrey),
      fmt::arg("red", plot::style::kRed),
      fmt::arg("side_margins", plot::style::kStackedSideMargins));
  return plot::draw_figure(stem, body, plot::FigureSize{640, 560, 11});
}

}  // namespace hribench::repro
