// trace.csv: one row per log period of simulated time (the output contract, README).
// A run keeps its trace as typed rows (TraceRow); trace_csv only serialises them, and
// read_trace_csv is the one way back from a trace.csv on disk.
#ifndef HRIBENCH_CORE_TRACE_H_
#define HRIBENCH_CORE_TRACE_H_

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hribench/controller/platform.h"
#include "hribench/sim/world.h"

namespace hribench::core {

/// One row of trace.csv: the world at one instant, in SI units (drives in -100..100).
struct TraceRow {
  int64_t t_us = 0;                ///< Simulated time, µs (printed as t_s, 0.01 s).
  sim::Vec2 position_m{0.0, 0.0};  ///< Robot centre, world frame, m.
  double heading_rad = 0.0;        ///< Robot heading, counter-clockwise from +x, rad.
  /// Wheel drives, -kFullDrive..kFullDrive (printed as wheel1..3 in -1..1).
  std::array<int8_t, controller::kNumWheels> drive{};
  double servo1_deg = 90.0;       ///< Servo 1 angle, degrees (90: upright).
  double servo2_deg = 90.0;       ///< Servo 2 angle, degrees (90: upright).
  sim::Vec2 arm_tip_m{0.0, 0.0};  ///< Arm tip projected on the floor, world frame, m.
  bool arm_reacting = false;      ///< Either servo is commanded away from upright.
  /// Each sensor's latest range, m; nullopt when it had no echo (an empty field).
  std::array<std::optional<double>, controller::kNumSensors> reading_m{};
  /// Rim to the nearest person's surface, m. NaN when the run cannot know it (a recorded
  /// run without a track, bench/lab): trace.csv leaves the field empty.
  double clearance_m = 0.0;
  double arm_clearance_m = 0.0;  ///< Arm tip to the nearest person's surface, m; NaN likewise.
  /// Each person's centre, world frame, m (h1, h2, ...); NaN likewise (an empty field).
  std::vector<sim::Vec2> people_m;
  /// Clearance - S_p of the speed and separation check (docs/ssm.md), m; the last column,
  /// after the people's. nullopt (an empty field) only in a trace written before it existed.
  std::optional<double> ssm_margin_m;
  /// The faults in force, '+'-joined names ("sonar[1].off+motor[2].stall"); "" for none.
  std::string faults;

  bool operator==(const TraceRow&) const = default;
};

/// The row for the current world state. `readings` are the sensors' latest ranges.
TraceRow make_trace_row(const sim::WorldModel& model, const sim::WorldState& state,
                        const std::array<std::optional<double>, controller::kNumSensors>& readings,
                        double clearance_m, double arm_clearance_m);

/// One column of trace.csv: its name and the number of decimals it is printed with.
struct TraceColumn {
  std::string name;  ///< e.g. "robot_x_m"; people's columns are h1_x_m, h1_y_m, h2_x_m, ...
  int decimals = 0;  ///< Digits after the point (wheelN: 2, in -1..1; arm_reacting: 0).
};

/// The columns of trace.csv for `num_humans` people, in file order: the fixed ones, the
/// people's (h1_x_m, h1_y_m, ...), then ssm_margin_m.
std::vector<TraceColumn> trace_columns(size_t num_humans);

/// The value of column `col` (an index into trace_columns) of `row`, in the column's units
/// (t_s in s, wheelN in -1..1, arm_reacting 0 or 1); nullopt for an empty field (a reading
/// without echo).
std::optional<double> trace_value(const TraceRow& row, size_t col);

/// trace.csv for `num_humans` people: the header, then one line per row. Every row must
/// hold `num_humans` people.
std::string trace_csv(const std::vector<TraceRow>& rows, size_t num_humans);

/// Time `t_us` as trace.csv prints it (0.01 s) and reading that text back gives it, s.
double printed_t_s(int64_t t_us);

/// `row` with every value rounded as trace.csv prints it (t to 0.01 s, positions to 0.1 mm,
/// heading to 1e-5 rad, servos to 0.1°, readings to 1 mm, clearances to 0.1 mm), exactly as
/// reading the printed text back gives it. Figures are computed from printed rows, so a
/// figure drawn from a run in memory and one drawn later from its trace.csv agree to the
/// byte.
TraceRow as_printed(const TraceRow& row);

/// Reads a trace.csv that trace_csv wrote: its columns exactly (any number of people), every
/// field a number except empty readings (nullopt) and empty clearance, arm clearance and
/// person fields (NaN: a recorded run's unknowns), time rising from row to row. A trace
/// written before ssm_margin_m existed (no such last column) reads with it unset. Throws CsvError
/// "FILE:LINE:COL: ..." when the file cannot be read, a column is missing or out of place, a
/// field is not a number or a time does not come after the one before.
std::vector<TraceRow> read_trace_csv(const std::filesystem::path& path);

/// Refuses the rows of a trace.csv (read from `source`) that end before the run did: a file
/// cut at a row boundary reads as a shorter run, which figures and replay pages would show
/// as if it were the whole one. `duration_s` is the run's length (summary.json's); the last
/// row may lie up to one log period (the rows' own spacing) and the printing's 0.005 s
/// before it. Throws CsvError "FILE:LINE:1: ..." at the last row otherwise.
void check_trace_reaches_end(const std::vector<TraceRow>& rows, const std::string& source,
                             double duration_s);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_TRACE_H_
