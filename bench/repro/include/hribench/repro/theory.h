// Theory beside simulation: a person walking straight at the robot, along a sensor's axis,
// at constant speed. docs/theory.md derives the model; this file computes it, builds the
// matching scenarios and compares the two.
#ifndef HRIBENCH_REPRO_THEORY_H_
#define HRIBENCH_REPRO_THEORY_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hribench/core/scenario.h"
#include "hribench/plot/gnuplot.h"

namespace hribench::repro {

/// The constants of the head-on model, all from a scenario's platform, sensors and robot
/// and the board's per-call costs (kFirmwareCosts). docs/theory.md derives them.
struct ApproachModel {
  double safe_distance_m = 0.5;   ///< D: a reading below it is an intrusion.
  double top_speed_mps = 0.2045;  ///< V: base speed on a primitive.
  double spin_up_tau_s = 0.079;   ///< tau: first-order motor lag.
  double ping_s = 0.0;  ///< One ping of the approached sensor with the person at D, call to return.
  double sweep_s = 0.0;  ///< Between two senses of one sensor while nobody is inside D: one
                         ///< ping with an echo, five without, the idle state report, the loop.
  double sense_to_base_s = 0.0;  ///< From the sense that finds the person inside D to the
                                 ///< wheels' command: the echo, the state report and, arm-first,
                                 ///< the arm move, its hold and the re-measure.
  /// Earliest base start after the person crosses D: a sense right at the crossing.
  double base_start_min_s() const { return sense_to_base_s; }
  /// Latest base start: a sense just before the crossing, the next one a sweep later.
  double base_start_max_s() const { return sweep_s + sense_to_base_s; }
};

/// The model for `scenario`'s platform, sensors, safe distance, holds and algorithm.
ApproachModel approach_model(const core::Scenario& scenario);

/// Distance the base has moved u_s after its wheels started from rest, m:
/// V (u - tau (1 - exp(-u / tau))), 0 for u <= 0.
double base_escape_m(const ApproachModel& m, double u_s);

/// Clearance s_s after the person crossed D walking at v_mps, with the base starting
/// base_start_s after the crossing: D - v s + base_escape(s - base_start).
double approach_clearance_m(const ApproachModel& m, double v_mps, double base_start_s, double s_s);

/// What the model predicts for one walking speed, for the earliest and latest base start.
struct ApproachPrediction {
  double v_mps = 0.0;  ///< Walking speed, m/s.
  /// Smallest clearance of an intrusion (best: earliest start, worst: latest); nullopt when
  /// v >= V, where the clearance falls until contact however early the base starts.
  std::optional<double> min_clearance_best_m, min_clearance_worst_m;
  /// Time from the crossing to contact; nullopt when the base keeps a clearance > 0.
  std::optional<double> contact_best_s, contact_worst_s;
};

/// Smallest clearance for a base start L: at the instant the base matches the person's
/// speed, s* = tau ln(V / (V - v)) after it started: D - v (L + tau) + (V - v) s*.
double min_clearance_m(const ApproachModel& m, double v_mps, double base_start_s);

/// Time from the crossing to contact for a base start L, or nullopt (bisection on the
/// clearance, which falls monotonically until its minimum).
std::optional<double> contact_after_s(const ApproachModel& m, double v_mps, double base_start_s);

/// Both bounds of the model at speed v_mps.
ApproachPrediction predict_head_on(const ApproachModel& m, double v_mps);

/// A head-on scenario: robot at the origin facing +x, one person of radius 0.2 m on sensor
/// 1's axis (30 deg) at rim clearance `start_clearance_m`, walking at `v_mps` through the
/// robot's centre and on; `duration_s` of simulated time.
core::Scenario head_on_scenario(controller::AlgorithmId algorithm, double v_mps,
                                double start_clearance_m, double duration_s);

/// One simulated head-on run beside its prediction.
struct TheoryRow {
  double v_mps = 0.0;                                                      ///< Walking speed, m/s.
  controller::AlgorithmId algorithm = controller::AlgorithmId::kArmFirst;  ///< Algorithm run.
  int phase = 0;                   ///< Which start offset (shifts the sweep phase at the crossing).
  double start_clearance_m = 0.0;  ///< Where the person started.
  double cross_s = 0.0;            ///< When they crossed D: (start - D) / v.
  double sim_min_clearance_m = 0.0;           ///< Run's minimum clearance.
  std::optional<double> sim_contact_after_s;  ///< First contact minus cross_s.
  ApproachPrediction theory;                  ///< The model's band for this speed and algorithm.
  bool agrees = false;  ///< The simulated value lies inside the predicted band (+-5 mm, +-20 ms).
};

/// Runs every speed in `speeds_mps` under both algorithms with `phases` start offsets
/// spread over one sweep, and predicts each. `base` supplies platform, sensors and robot
/// settings (a default Scenario gives the paper's robot).
std::vector<TheoryRow> compare_head_on(const core::Scenario& base,
                                       const std::vector<double>& speeds_mps, int phases);

/// theory.csv: one row per run.
std::string theory_csv(const std::vector<TheoryRow>& rows);

/// Writes STEM-curve.csv (the model over a fine grid of speeds) and draws STEM: minimum
/// clearance for v < V and time to contact for v >= V, bands of theory and points of
/// simulation for both algorithms. Reads `rows_file` (theory.csv, relative to STEM's folder).
plot::FigureFiles draw_theory_figure(const std::filesystem::path& stem,
                                     const std::string& rows_file, const core::Scenario& base,
                                     double max_speed_mps);

/// Walking speeds of the comparison, m/s: below the base's top speed (clearance kept), near
/// it, and above it up to ISO/TS 15066's 1.6 m/s walking speed (contact).
inline const std::vector<double> kTheorySpeedsMps = {0.05, 0.1, 0.15, 0.18, 0.25,
                                                     0.4,  0.8, 1.2,  1.6};

/// What write_theory_comparison wrote.
struct TheoryReport {
  std::vector<TheoryRow> rows;  ///< Every simulated run beside its prediction.
  int agreeing = 0;             ///< Rows whose simulated value lies in the predicted band.
  std::filesystem::path csv;    ///< DIR/theory.csv.
  plot::FigureFiles figure;     ///< DIR/theory.
};

/// Runs compare_head_on over kTheorySpeedsMps with `phases` start offsets (default 4) and
/// writes DIR/theory.csv, DIR/theory-curve.csv and the figure DIR/theory.
TheoryReport write_theory_comparison(const std::filesystem::path& dir,
                                     const core::Scenario& base = {}, int phases = 4);

}  // namespace hribench::repro

#endif  // HRIBENCH_REPRO_THEORY_H_
