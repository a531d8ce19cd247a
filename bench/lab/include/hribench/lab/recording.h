// A recording of the real robot (every byte its serial port gave) turned into the run data
// of a simulated run: trace rows, actuator events and metrics, scored by the same
// core::WorldDriver. The robot's pose is dead-reckoned: its wheel commands, at the times
// its clock gave them, drive the calibrated motor model of the scenario's platform in a
// world without people or obstacles. What needs ground truth (clearances, contacts,
// intrusions, missed pings) comes from a track file when one is given, and is unknown
// otherwise (NaN in the trace, an empty field in trace.csv, null in summary.json).
#ifndef HRIBENCH_LAB_RECORDING_H_
#define HRIBENCH_LAB_RECORDING_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hribench/controller/telemetry.h"
#include "hribench/core/input_error.h"
#include "hribench/core/scenario.h"
#include "hribench/core/world_driver.h"
#include "hribench/lab/frame_stream.h"
#include "hribench/lab/track.h"

namespace hribench::lab {

/// A recording that holds no run: no Hello or Start frame, or another protocol version.
/// Reported as the message alone.
class RecordingError : public core::InputError {
 public:
  explicit RecordingError(const std::string& message) : core::InputError("", 0, 0, message) {}
};

/// Why a recording ended (summary.json "stopped").
enum class StopReason {
  kDuration,     ///< The robot's clock reached the duration: "duration".
  kInterrupted,  ///< Ctrl-C: "interrupted".
  kVanished,     ///< The port went away (USB pulled, the other end closed): "port vanished".
  kRobotReset,   ///< A Hello frame after Start (the board rebooted): "robot reset".
};

/// The name summary.json gives `reason`.
const char* stop_name(StopReason reason);
/// The reason named `name`; nullopt when it names none.
std::optional<StopReason> find_stop(const std::string& name);

/// How a recording's bytes become a run.
struct RecordingSettings {
  /// The world the run happened in: platform and sensor constants, the people's radii, the
  /// safe distance, the log period, and the name, algorithm and seed reported.
  core::Scenario scenario;
  double duration_s = 0.0;     ///< The run ends at this time of the robot's clock at the latest, s.
  std::optional<Track> track;  ///< Ground truth from the lab; none: unknown.
  StopReason stop = StopReason::kDuration;  ///< Why recording ended.
};

/// What the link carried besides the run.
struct RecordingStats {
  StreamCounts counts;           ///< Frames, bad frames, dropped frames, time gaps.
  uint8_t protocol_version = 0;  ///< Of the Hello frame.
  /// The reset cause (MCUSR bits, controller::telemetry::kReset*) of every Hello frame seen:
  /// the start's, and the one of a reset that ended the recording.
  std::vector<uint8_t> reset_causes;
  bool config_acked = false;             ///< A ConfigAck frame came before Start.
  bool config_from_host = false;         ///< It said the host's configuration is in force.
  controller::telemetry::Config config;  ///< The configuration it reported.
};

/// A State frame: the controller's phase in force from `t_us` (since Start) on.
struct PhaseChange {
  int64_t t_us = 0;
  controller::Phase phase = controller::Phase::kIdle;
};

/// The phase in force at each of `rows`' times: that of the last State frame at or before
/// it, named as trace.csv's phase column names it ("idle", "sensing", "arm-hold",
/// "base-hold"; "" before the first). `changes` in time order.
std::vector<std::string> row_phases(const std::vector<PhaseChange>& changes,
                                    const std::vector<core::TraceRow>& rows);

/// A decoded recording.
struct RecordedRun {
  core::RunOutput run;  ///< runner "robot"; trace rows, events, metrics.
  /// Per trace row, the controller's phase (row_phases): the trace's last column, phase,
  /// which a simulated run's trace does not have (its board ignores report_state).
  std::vector<std::string> phase;
  RecordingStats stats;
  bool tracked_people = false;  ///< Clearances come from a track (else unknown).
  bool tracked_robot = false;   ///< The robot's position comes from a track (else dead-reckoned).
  StopReason stop = StopReason::kDuration;
};

/// The robot's clock at the Start frame is t = 0; frames before it are the start-up
/// handshake. The run ends at settings.duration_s or at the last timed frame, whichever
/// comes first; a Hello frame after Start (a reset) ends it too. Throws RecordingError when
/// the bytes hold no Hello, speak another protocol version, or hold no Start frame.
RecordedRun decode_recording(const std::string& bytes, const RecordingSettings& settings);

/// summary.json of a recorded run: summary_json's keys, null for the metrics that need
/// ground truth when there is no track, then "pose" ("dead-reckoned" or "tracked"),
/// "people" ("tracked" or "unknown"), "stopped" and the link's counts (frames, bad_frames,
/// skipped_bytes, dropped_frames, time_gaps).
nlohmann::ordered_json recorded_summary_json(const RecordedRun& run);

/// trace.csv of a recorded run: core::trace_csv's columns, then phase.
std::string recorded_trace_csv(const RecordedRun& run);

/// Writes DIR/trace.csv (recorded_trace_csv), events.csv, missed_pings.csv and, last,
/// summary.json, creating
/// DIR (the raw bytes and the recording's settings are the caller's to write first).
void write_recorded_run_dir(const std::filesystem::path& dir, const RecordedRun& run);

}  // namespace hribench::lab

#endif  // HRIBENCH_LAB_RECORDING_H_
