// Calibrating the base speed model from a measured table (the paper's Table III, or a
// user's own robot): distance travelled against drive time, d = v (t - t0).
#ifndef HRIBENCH_REPRO_CALIBRATION_H_
#define HRIBENCH_REPRO_CALIBRATION_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hribench/plot/gnuplot.h"

namespace hribench::repro {

/// One measurement: the wheels driven for dt_ms, the base moved dd_cm.
struct SpeedSample {
  double dt_ms = 0.0;  ///< Drive time, ms; > 0.
  double dd_cm = 0.0;  ///< Distance travelled, cm.
  int line = 0;        ///< 1-based line in the file it came from (0: built in code).
  /// Drive of the run, percent of full drive (the enables' PWM duty), in (0, 100]; only
  /// when the table has a duty_pct column (else every run was at full drive).
  std::optional<double> duty_pct;
};

/// Reads a CSV with columns dt_ms and dd_cm and optionally duty_pct (others allowed,
/// ignored). Throws CsvError ("FILE:LINE:COL: ...") for a missing column, a field that is
/// not a number, dt_ms <= 0, dd_cm < 0, duty_pct outside (0, 100], fewer than two rows or
/// a single distinct dt_ms.
std::vector<SpeedSample> read_speed_table(const std::string& path);

/// The speed model fitted to a table.
struct SpeedFit {
  int n = 0;                          ///< Number of samples.
  double speed_cm_per_ms = 0.0;       ///< Least-squares slope of dd on dt.
  double intercept_cm = 0.0;          ///< Least-squares intercept; negative: a start-up lag.
  double lag_ms = 0.0;                ///< -intercept / slope: the t0 of d = v (t - t0).
  double mean_ratio_cm_per_ms = 0.0;  ///< The paper's estimate: the mean of dd / dt.
  double rms_residual_cm = 0.0;       ///< Root mean square of the fit's residuals.
  double max_abs_residual_cm = 0.0;   ///< Largest residual, in magnitude.
  double r_squared = 0.0;             ///< Coefficient of determination of the fit.
  std::vector<double> residuals_cm;   ///< dd - (slope dt + intercept), per sample.

  /// The scenario `platform:` top speed that applies the fit, m/s (1 cm/ms = 10 m/s).
  double top_speed_mps() const { return speed_cm_per_ms * 10.0; }
  /// The scenario `platform:` spin-up lag, s. A first-order lag tau behind a top speed v
  /// travels v (t - tau (1 - exp(-t / tau))), which is v (t - tau) once t >> tau, so the
  /// fitted lag is tau; a negative lag (the base ran ahead of the line) clamps to 0.
  double spin_up_tau_s() const { return lag_ms > 0.0 ? lag_ms / 1000.0 : 0.0; }
};

/// Fits the model by least squares (Eigen's QR on [dt 1] x = dd). Needs two or more
/// samples with at least two distinct dt_ms (read_speed_table checks this).
SpeedFit fit_speed(const std::vector<SpeedSample>& samples);

/// Why `fit` cannot be a robot a scenario describes, or "" when it can: a number of the fit
/// that is not finite, a speed that is not positive ("distance must grow with drive
/// time"), or a top_speed_mps or spin-up lag outside the plausible range that `run` checks
/// the scenario's keys against (core/plausible_ranges.h), so a fit calibrate accepts is a
/// platform `run` accepts.
std::string implausible_fit(const SpeedFit& fit);

/// The motor model fitted to runs at several drives (a table with duty_pct): a deadband D
/// and a linear region, d = k (u - D) (t - t0) for a run at duty u > D driven for t ms,
/// with one lag t0 for every duty (a first-order lag's time constant does not depend on
/// the speed it heads for). Fitted by linear least squares on the runs that moved
/// (dd_cm > 0) in the expanded form d = a u t + b u + c t + e (Eigen's QR), whence
/// k = a, t0 = -b / a and D = -c / a; the fourth coefficient e (= k D t0) is left free,
/// which keeps the problem linear and is exact on data the model describes.
struct DutyFit {
  int n = 0;                             ///< Runs that moved, which the fit uses.
  int stalled = 0;                       ///< Runs with dd_cm = 0 (inside the deadband).
  double max_stalled_duty_pct = 0;       ///< Largest duty among the stalled runs (0: none).
  double slope_cm_per_ms_per_pct = 0.0;  ///< k: base speed per percent above the deadband.
  double deadband_pct = 0.0;             ///< D: the duty up to which the base stands.
  double lag_ms = 0.0;                   ///< t0: the common start-up lag.
  double rms_residual_cm = 0.0;          ///< Root mean square of the residuals.
  double max_abs_residual_cm = 0.0;      ///< Largest residual, in magnitude.
  double r_squared = 0.0;                ///< Coefficient of determination.
  std::vector<double> residuals_cm;      ///< dd - distance_cm(u, t), per run that moved.

  /// Base speed at full drive, cm/ms: k (100 - D).
  double full_speed_cm_per_ms() const { return slope_cm_per_ms_per_pct * (100.0 - deadband_pct); }
  /// The scenario's platform.top_speed_mps, m/s.
  double top_speed_mps() const { return full_speed_cm_per_ms() * 10.0; }
  /// The scenario's platform.spin_up_tau_s, s (a negative lag clamps to 0).
  double spin_up_tau_s() const { return lag_ms > 0.0 ? lag_ms / 1000.0 : 0.0; }
  /// The scenario's platform.motor_deadband_pct (a slightly negative fit clamps to 0).
  double motor_deadband_pct() const { return deadband_pct > 0.0 ? deadband_pct : 0.0; }
  /// The fitted distance of a run at duty u driven t ms, cm (0 inside the deadband).
  double distance_cm(double duty_pct, double dt_ms) const;
};

/// Fits DutyFit to samples that all have duty_pct. Throws core::CsvError naming `path`
/// when the runs that moved cannot separate the four coefficients (fewer than four of
/// them, or not at two or more duties and two or more drive times).
DutyFit fit_duty(const std::vector<SpeedSample>& samples, const std::string& path);

/// Why a duty fit cannot be a robot a scenario describes, or "" when it can (as
/// implausible_fit, plus the deadband against platform.motor_deadband_pct's range).
std::string implausible_duty_fit(const DutyFit& fit);

/// The duty fit as JSON: n, stalled, max_stalled_duty_pct, slope_cm_per_ms_per_pct,
/// deadband_pct, lag_ms, full_speed_cm_per_ms, rms_residual_cm, max_abs_residual_cm,
/// r_squared, residuals_cm and the `platform` keys that apply it.
nlohmann::ordered_json duty_fit_json(const DutyFit& fit);

/// The YAML a user pastes into a scenario to run the bench on a duty fit.
std::string platform_yaml(const DutyFit& fit);

/// Writes STEM-data.csv (duty_pct, dt_ms, dd_cm, speed_cm_per_ms: dd / (dt - t0)) and
/// draws STEM: each run's speed against its duty with the fitted deadband and line.
plot::FigureFiles draw_duty_figure(const std::filesystem::path& stem,
                                   const std::vector<SpeedSample>& samples, const DutyFit& fit);

/// The fit as JSON: speed_cm_per_ms, intercept_cm, lag_ms, mean_ratio_cm_per_ms,
/// rms_residual_cm, then n, max_abs_residual_cm, r_squared, residuals_cm and the
/// `platform` keys that apply it.
nlohmann::ordered_json speed_fit_json(const SpeedFit& fit);

/// The YAML a user pastes into a scenario to run the bench on the fitted model.
std::string platform_yaml(const SpeedFit& fit);

/// Writes STEM-data.csv (dt_ms, dd_cm, fit_cm, residual_cm) and draws STEM: the data
/// with the fit and the mean-ratio line above, the residuals below.
plot::FigureFiles draw_calibration_figure(const std::filesystem::path& stem,
                                          const std::vector<SpeedSample>& samples,
                                          const SpeedFit& fit);

}  // namespace hribench::repro

#endif  // HRIBENCH_REPRO_CALIBRATION_H_
