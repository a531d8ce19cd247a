// hribench replay DIR/serial.bin [--out DIR2] [--track FILE] [--track-offset-s S]
//
// Decodes a recording of the real robot again (docs/lab.md): the bytes of DIR/serial.bin
// with the settings of DIR/recording.json, DIR/scenario.yaml and DIR/track.csv give the files
// `record` wrote. A track added now (--track) joins the recording's files.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/io/files.h"
#include "lab_support.h"

namespace hribench::cli {
namespace {

struct ReplayArgs {
  std::string serial_bin;
  std::string out;
  std::string track;
  std::optional<double> track_offset_s;
};

std::string read_whole(const std::filesystem::path& path, const std::string& what) {
  const std::optional<std::string> text = io::read_file(path);
  if (!text) throw core::InputError(path.string(), 0, 0, "cannot read the " + what);
  return *text;
}

void replay(const ReplayArgs& args) {
  // everything is read and checked before anything is written
  const std::filesystem::path bin(args.serial_bin);
  const std::filesystem::path dir = bin.parent_path().empty() ? "." : bin.parent_path();
  const std::string bytes = read_whole(bin, "recording");
  lab::RecordingInfo info = lab::read_recording_info(dir / "recording.json");
  ScenarioOverrides overrides;
  overrides.algorithm = info.algorithm;
  overrides.seed = info.seed;
  overrides.params = info.params;
  std::optional<std::string> scenario_text;
  std::string scenario_path;
  if (info.scenario) {
    scenario_path = (dir / "scenario.yaml").string();
    scenario_text = read_whole(scenario_path, "scenario");
  }
  const core::Scenario scenario = load_lab_scenario(scenario_path, overrides);

  std::optional<std::string> track_text;
  std::filesystem::path track_path;
  if (!args.track.empty()) {
    track_path = args.track;
    info.track = true;
    if (args.track_offset_s) info.track_offset_s = *args.track_offset_s;
  } else if (info.track) {
    track_path = dir / "track.csv";
    if (args.track_offset_s) info.track_offset_s = *args.track_offset_s;
  }
  lab::RecordingSettings settings;
  settings.scenario = scenario;
  settings.duration_s = info.duration_s;
  settings.stop = info.stop;
  if (info.track) {
    track_text = read_whole(track_path, "track file");
    settings.track = lab::read_track_csv(track_path, info.track_offset_s);
  }
  // decoded once before writing, so a recording that holds no run writes nothing
  lab::decode_recording(bytes, settings);

  const std::filesystem::path out = args.out.empty() ? dir : std::filesystem::path(args.out);
  lab::write_recording_files(out, bytes, info, scenario_text, track_text);
  decode_into(out, bytes, settings);
}

void add_replay_command(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Decode a recording of the robot (DIR/serial.bin) again into the files `record` wrote "
      "(docs/lab.md)");
  cmd->add_option("serial_bin", args->serial_bin,
                  "DIR/serial.bin of a recording (DIR/recording.json beside it)")
      ->required();
  cmd->add_option("--out", args->out, "Output directory (default: DIR itself)")->check(kNonEmpty);
  cmd->add_option("--track", args->track,
                  "Tracked positions to use instead of DIR/track.csv (CSV t_s,body,x_m,y_m)")
      ->check(kNonEmpty);
  cmd->add_option("--track-offset-s", args->track_offset_s,
                  "The track's time of the robot's Start frame, s (default: the recording's, "
                  "else 0)");
  cmd->callback([args] { replay(*args); });
}

const CommandRegistration kRegistration{46, add_replay_command};

}  // namespace
}  // namespace hribench::cli
