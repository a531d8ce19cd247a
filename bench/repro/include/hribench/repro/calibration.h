// Calibrating the base speed model from a measured table (the paper's Table III, or a
// user's own robot): distance travelled against drive time, d = v (t - t0).
#ifndef HRIBENCH_REPRO_CALIBRATION_H_
#define HRIBENCH_REPRO_CALIBRATION_H_

#include <filesystem>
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
};

/// Reads a CSV with columns dt_ms and dd_cm (others allowed, ignored). Throws CsvError
/// ("FILE:LINE: ...") for a missing column, a field that is not a number, dt_ms <= 0,
/// dd_cm < 0, fewer than two rows or a single distinct dt_ms.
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
