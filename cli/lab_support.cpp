#include "lab_support.h"

#include <fmt/format.h>

namespace hribench::cli {

core::Scenario load_lab_scenario(const std::string& path, const ScenarioOverrides& overrides) {
  if (!path.empty()) return load_scenario(path, overrides);
  core::Scenario scenario;
  scenario.name = "lab";
  scenario.duration_s = 3600.0;
  apply_overrides(scenario, overrides);
  return scenario;
}

void decode_into(const std::filesystem::path& dir, const std::string& bytes,
                 const lab::RecordingSettings& settings) {
  const lab::RecordedRun run = lab::decode_recording(bytes, settings);
  lab::write_recorded_run_dir(dir, run);
  const core::Summary& s = run.run.summary;
  const lab::StreamCounts& c = run.stats.counts;
  fmt::print("{}: {} {} on the robot, {:.2f} s (stopped: {}), pose {}", dir.string(),
             run.run.scenario, run.run.algorithm, s.duration_s, lab::stop_name(run.stop),
             run.tracked_robot ? "tracked" : "dead-reckoned");
  if (run.tracked_people) {
    fmt::print(", min clearance {:.3f} m, {} contact(s)", s.min_clearance_m, s.contacts);
  } else {
    fmt::print(", clearances unknown (no --track)");
  }
  fmt::print("; {} arm reaction(s), {} base move(s)\n", s.arm_reactions, s.base_moves);
  fmt::print(
      "  link: {} frames, {} bad, {} bytes skipped, {} dropped by the robot, {} time gap(s)\n",
      c.frames, c.bad_frames, c.skipped_bytes, c.dropped_frames, c.time_gaps);
}

}  // namespace hribench::cli
