// A run directory as an MCAP file (the ROS 2 bag default; the format is public at
// mcap.dev/spec), for Foxglove and Lichtblick: JSON messages under Foxglove schema names.
#ifndef HRIBENCH_VIEW_MCAP_EXPORT_H_
#define HRIBENCH_VIEW_MCAP_EXPORT_H_

#include <filesystem>
#include <string>

#include "hribench/core/scenario.h"

namespace hribench::view {

/// The MCAP bytes of the run in `dir` (trace.csv, events.csv, summary.json). Topics, all
/// JSON-encoded, log time = the row's simulated time:
///   /robot           foxglove.FrameTransform  world -> base_link, every trace row
///   /scene           foxglove.SceneUpdate     people (cylinders) and, with a scenario,
///                                            boxes and walls (cubes), every 10th row
///   /sensors/s1..s6  hribench.Range           {range_m} (null: no echo) when it changes
///   /clearance       hribench.Clearance       {clearance_m, arm_clearance_m, safe_distance_m}
///   /events          hribench.ActuatorEvent   events.csv rows
/// Uncompressed chunks of about 1 MiB with message indexes, a summary section (schemas,
/// channels, statistics, chunk indexes), summary offsets and CRCs. `scenario` may be null
/// (people get the default radius, no obstacles). Throws core::CsvError / ViewError on bad
/// input, like load_replay_run.
std::string run_mcap(const std::filesystem::path& dir, const core::Scenario* scenario);

}  // namespace hribench::view

#endif  // HRIBENCH_VIEW_MCAP_EXPORT_H_
