// The replay page of one or more runs: a single self-contained HTML file (player script,
// styles and the runs' data inline, nothing fetched) that plays the runs side by side on one
// clock. The player's sources live in viewer/ and are embedded at build time.
#ifndef HRIBENCH_VIEW_REPLAY_H_
#define HRIBENCH_VIEW_REPLAY_H_

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hribench/core/input_error.h"
#include "hribench/core/scenario.h"

namespace hribench::view {

/// A run directory that cannot be shown: a bad-input error like every other
/// (core::InputError, "FILE[:LINE[:COLUMN]]: MESSAGE"), reported once at the CLI's edge.
/// The loaders throw core::CsvError for a malformed trace.csv or events.csv.
class ViewError : public core::InputError {
 public:
  using core::InputError::InputError;
};

/// One run as the player reads it: {label, summary, trace (one array per column, null for
/// an empty field), events, geometry}.
///
/// Reads DIR/trace.csv, DIR/events.csv and DIR/summary.json. `scenario` (may be null) gives
/// the geometry: robot and sensor-ring radii, cone angle, range limit, people's radii, boxes
/// and walls, safe distance. Without it the platform defaults are drawn (0.25 m rim, 30 deg
/// cones), people get the default 0.2 m radius, no obstacles are drawn, and the safe
/// distance is summary.json's. Sensor bearings and wheel directions are the platform tables
/// (controller/platform.h, sim/kinematics.h) either way.
///
/// The run directory is read by core::read_run_dir (core/run_dir_reader.h). Throws
/// core::CsvError for a malformed CSV or a trace cut short of the run, core::RunDirError for a
/// missing directory or a missing or malformed summary.json, trace.csv or events.csv, and
/// ViewError for a scenario that does not fit the run (other people, other name).
nlohmann::json load_replay_run(const std::filesystem::path& dir, const core::Scenario* scenario);

/// The page for `runs` (each from load_replay_run), side by side in the given order.
/// Embedded JSON has every '<' written as \u003c, so no "</script>" can end its element.
std::string replay_html(const std::vector<nlohmann::json>& runs);

/// Writes replay_html(runs) to `out` atomically (io::write_file_atomic).
void write_replay(const std::filesystem::path& out, const std::vector<nlohmann::json>& runs);

/// For `demo`: DIR/replay.html of the run in `dir`, drawn with `scenario`'s geometry.
/// Returns the page's path. Throws like load_replay_run.
std::filesystem::path write_run_replay(const std::filesystem::path& dir,
                                       const core::Scenario& scenario);

/// For `demo`: one page at `out` playing the runs in `dirs` (e.g. the algorithms on one
/// scenario) side by side, all drawn with `scenario`'s geometry.
void write_comparison_replay(const std::filesystem::path& out,
                             const std::vector<std::filesystem::path>& dirs,
                             const core::Scenario& scenario);

}  // namespace hribench::view

#endif  // HRIBENCH_VIEW_REPLAY_H_
