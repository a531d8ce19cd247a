// The data of a run's figures in the style of the paper's Fig. 7 and Fig. 8 (panels.h draws
// them): numbered step markers along each path, the arm and base over time, the safe circle
// at a few instants and the sensor cones at the first reaction, all computed from the run's
// trace rows, its first actuator command and its scenario's geometry.
#ifndef HRIBENCH_REPRO_FIGURE_DATA_H_
#define HRIBENCH_REPRO_FIGURE_DATA_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hribench/core/scenario.h"
#include "hribench/core/trace.h"
#include "hribench/core/world_driver.h"

namespace hribench::repro {

/// Options of the run figures.
struct RunFigureOptions {
  /// Period of the numbered markers on the paths, s; default 1. The paper numbers "steps"
  /// without a time scale; scenarios/paper-s1.yaml and paper-s2.yaml take them as 1 s
  /// apart, step 1 at t = 0.
  double step_s = 1.0;
  /// Number of instants, spread over the run, at which the safe-distance circle is drawn
  /// around the robot (besides the first reaction, which always gets one); default 2.
  int circle_instants = 2;
};

/// What the run figures need of a run. figure_run builds it from a run in memory,
/// read_figure_run from a run directory on disk; the two give the same figures.
struct FigureRun {
  std::string scenario;          ///< Scenario name, for titles.
  std::string algorithm;         ///< Algorithm name, for titles.
  double safe_distance_m = 0.5;  ///< The run's safe distance, m.
  /// Minimum clearance of the summary, m; NaN when the run cannot know it (a recording
  /// without a track, bench/lab: null in summary.json).
  double min_clearance_m = 0.0;
  int contacts = 0;  ///< Contacts of the summary (0 when unknown, as min_clearance_m).
  /// summary.json's "pose" of a recording: "dead-reckoned" or "tracked"; "" for a
  /// simulated run, whose pose is the simulation's.
  std::string pose;
  /// Whether the trace knows where the people were (a recording without a track does not:
  /// its person columns are empty, NaN).
  bool people_known = true;
  std::optional<int64_t> first_reaction_us;  ///< First actuator command, µs; none: nullopt.
  /// The trace, every value as trace.csv prints it (core::as_printed).
  std::vector<core::TraceRow> trace;
};

/// The figures' view of a run in memory (throws std::invalid_argument when it was not
/// traced).
FigureRun figure_run(const core::RunOutput& run);

/// The figures' view of a run directory, read by core::read_run_dir: DIR/trace.csv,
/// DIR/summary.json (scenario, algorithm, safe_distance_m, min_clearance_m and contacts,
/// which a recording without a track leaves null, and a recording's pose) and
/// DIR/events.csv (the first row's t_s). Throws core::InputError, "FILE[:LINE:COL]: ...",
/// for a file that is missing or cannot be read as such, a trace cut short of the run, or a
/// summary.json without one of those keys.
FigureRun read_figure_run(const std::filesystem::path& run_dir);

/// The data files of one run's figures, written beside its trace.csv.
struct RunFigureData {
  std::filesystem::path steps;     ///< steps.csv: numbered markers of every body.
  std::filesystem::path motion;    ///< motion.csv: arm reaction, base drive and speed over time.
  std::filesystem::path circles;   ///< circles.csv: robot disc and safe circle at a few instants.
  std::filesystem::path cones;     ///< cones.csv: sensor cones at the first reaction.
  double first_reaction_s = -1.0;  ///< Time of the first actuator command, s; < 0: none.
};

/// Writes DIR/steps.csv, DIR/motion.csv, DIR/circles.csv and DIR/cones.csv (throws
/// std::invalid_argument for a trace of fewer than two rows, or one whose people are not
/// the scenario's).
RunFigureData write_run_figure_data(const std::filesystem::path& dir,
                                    const core::Scenario& scenario, const FigureRun& run,
                                    const RunFigureOptions& options = {});

}  // namespace hribench::repro

#endif  // HRIBENCH_REPRO_FIGURE_DATA_H_
