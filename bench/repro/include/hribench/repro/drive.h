// Driving the simulated base on one Table I primitive for a set time, as the paper did to
// measure its speed (section III-A), and the paper's Table III repeated in simulation.
#ifndef HRIBENCH_REPRO_DRIVE_H_
#define HRIBENCH_REPRO_DRIVE_H_

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hribench/controller/platform.h"
#include "hribench/plot/gnuplot.h"
#include "hribench/sim/world_model.h"

namespace hribench::repro {

/// The primitive with Table I label `name` ("+N", "-M", ...), or nullopt.
std::optional<controller::Primitive> find_primitive(std::string_view name);

/// The Table I labels in table order, comma separated, for messages.
std::string primitive_names();

/// Where a timed drive left the base.
struct DriveResult {
  double drive_s = 0.0;       ///< How long the wheels were driven, s.
  double coast_s = 0.0;       ///< Time after the stop until the wheels were at rest, s.
  sim::Vec2 displacement_m;   ///< Robot-frame displacement (the base starts at heading 0).
  double distance_m = 0.0;    ///< |displacement|.
  double heading_deg = 0.0;   ///< Direction of the displacement, robot frame, [0, 360).
  double rotation_deg = 0.0;  ///< Change of heading; 0 for a pure primitive.
};

/// Drives primitive `p` at full drive for `drive_s` from rest, stops the wheels, and
/// measures once the base is at rest (as one would with a tape measure). Uses the
/// simulator's motor and kinematics model with `platform`.
DriveResult drive_primitive(const sim::PlatformSpec& platform, controller::Primitive p,
                            double drive_s);

/// One row of the paper's Table III: drive time and distance measured on the real robot.
struct PaperTable3Row {
  int test;      ///< Test number.
  double dt_ms;  ///< Drive time, ms.
  double dd_cm;  ///< Distance measured, cm.
};

/// The paper's Table III (section III-A), verbatim: its twelve rows, read from
/// data/paper-table3.csv when the build is configured.
extern const std::span<const PaperTable3Row> kPaperTable3;

/// One row of the simulated Table III.
struct Table3Result {
  int test = 0;              ///< Table III's test number.
  double dt_ms = 0.0;        ///< Drive time, ms.
  double paper_dd_cm = 0.0;  ///< Distance the paper measured, cm.
  double sim_dd_cm = 0.0;    ///< Distance the simulated base travelled, cm.
  double diff_cm = 0.0;      ///< sim - paper.
};

/// Repeats Table III in simulation: each row's drive time on primitive `p`.
std::vector<Table3Result> reproduce_table3(const sim::PlatformSpec& platform,
                                           controller::Primitive p);

/// table3.csv: test,dt_ms,paper_dd_cm,sim_dd_cm,diff_cm.
std::string table3_csv(const std::vector<Table3Result>& rows);

/// Writes STEM-curve.csv (the simulated distance over a range of drive times) and draws
/// STEM: paper and simulation against drive time above, their difference below. Reads
/// `table3_file` (relative to STEM's folder) for the rows.
plot::FigureFiles draw_table3_figure(const std::filesystem::path& stem,
                                     const std::string& table3_file,
                                     const sim::PlatformSpec& platform, controller::Primitive p);

}  // namespace hribench::repro

#endif  // HRIBENCH_REPRO_DRIVE_H_
