// The files of a recorded run besides the run's own: DIR/serial.bin (every byte received),
// DIR/recording.json (what decoding it needs: duration, why it stopped, the overrides, the
// track's alignment), and copies of the scenario (DIR/scenario.yaml) and the track
// (DIR/track.csv) it was decoded with, so `hribench replay DIR/serial.bin` decodes it again
// into the same files.
#ifndef HRIBENCH_LAB_RECORDING_DIR_H_
#define HRIBENCH_LAB_RECORDING_DIR_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hribench/lab/recording.h"

namespace hribench::lab {

/// DIR/recording.json.
struct RecordingInfo {
  std::string port;                 ///< The port recorded from.
  std::string algorithm;            ///< --algorithm given at record time; "" for none.
  std::optional<uint64_t> seed;     ///< --seed given at record time.
  std::vector<std::string> params;  ///< --param NAME=VALUE given at record time, in order.
  bool scenario = false;            ///< DIR/scenario.yaml holds the scenario.
  double duration_s = 0.0;          ///< The run's longest duration on the robot's clock, s.
  StopReason stop = StopReason::kDuration;
  bool track = false;           ///< DIR/track.csv holds the track.
  double track_offset_s = 0.0;  ///< Its alignment (track.h).
};

/// Writes DIR/serial.bin, DIR/recording.json and the copies given (scenario.yaml,
/// track.csv), creating DIR; the raw files come first so nothing received is lost when
/// decoding then fails.
void write_recording_files(const std::filesystem::path& dir, const std::string& bytes,
                           const RecordingInfo& info,
                           const std::optional<std::string>& scenario_text,
                           const std::optional<std::string>& track_text);

/// Reads a recording.json that write_recording_files wrote; throws core::InputError naming
/// the file for a missing file, bad JSON or a missing or mistyped key.
RecordingInfo read_recording_info(const std::filesystem::path& path);

}  // namespace hribench::lab

#endif  // HRIBENCH_LAB_RECORDING_DIR_H_
