// hribench record PORT [SCENARIO.yaml] [--algorithm NAME] [--param NAME=VALUE]... [--seed N]
//                 [--duration S] [--out DIR] [--track FILE] [--track-offset-s S]
//
// Records a run of the real robot over its serial port (docs/lab.md): waits for the
// firmware's Hello after the reset that opening the port causes, sends the scenario's
// start-up Config as `fil` does, keeps every byte (DIR/serial.bin) until the duration, Ctrl-C
// or a vanished port, and decodes it into the files `run` writes.
#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/io/files.h"
#include "hribench/lab/recorder.h"
#include "lab_support.h"

namespace hribench::cli {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void on_sigint(int /*signal*/) {
  g_interrupted = 1;
}

struct RecordArgs {
  std::string port;
  std::string scenario;
  ScenarioOverrides overrides;
  std::optional<double> duration_s;
  std::string out;
  std::string track;
  double track_offset_s = 0.0;
  double hello_timeout_s = 5.0;
};

// the file's bytes, or a bad-input error naming it
std::string read_whole(const std::string& path, const std::string& what) {
  const std::optional<std::string> text = io::read_file(path);
  if (!text) throw core::InputError(path, 0, 0, "cannot read the " + what);
  return *text;
}

void record(const RecordArgs& args) {
  // everything is checked before the port is opened
  const core::Scenario scenario = load_lab_scenario(args.scenario, args.overrides);
  const double duration_s = args.duration_s.value_or(scenario.duration_s);
  std::optional<std::string> track_text;
  if (!args.track.empty()) {
    // a track that exists already is checked now; one written during the run, afterwards
    if (std::filesystem::exists(args.track)) lab::read_track_csv(args.track, args.track_offset_s);
  }
  const std::filesystem::path dir =
      args.out.empty() ? std::filesystem::path(default_run_dir(scenario).string() + "-robot")
                       : std::filesystem::path(args.out);

  lab::RecordOptions options;
  options.port = args.port;
  options.config.algorithm = scenario.robot.algorithm;
  options.config.params = scenario.params();
  options.duration_s = duration_s;
  options.hello_timeout_s = args.hello_timeout_s;
  options.interrupted = &g_interrupted;
  options.progress = [](const std::string& line) {
    fmt::print("  {}\n", line);
    std::fflush(stdout);
  };
  g_interrupted = 0;
  struct sigaction action {};
  action.sa_handler = on_sigint;  // no SA_RESTART: a blocked poll returns at once
  sigemptyset(&action.sa_mask);
  struct sigaction previous {};
  sigaction(SIGINT, &action, &previous);
  lab::RawRecording rec;
  try {
    rec = lab::record_port(options);
  } catch (...) {
    sigaction(SIGINT, &previous, nullptr);
    throw;
  }
  sigaction(SIGINT, &previous, nullptr);
  if (rec.stop == lab::StopReason::kVanished) {
    fmt::print("  {}: the port vanished (USB unplugged?); the {} bytes received are kept\n",
               args.port, rec.bytes.size());
  }

  // the raw data first: whatever happens next, nothing received is lost
  lab::RecordingInfo info;
  info.port = args.port;
  info.algorithm = args.overrides.algorithm;
  info.seed = args.overrides.seed;
  info.params = args.overrides.params;
  info.scenario = !args.scenario.empty();
  info.duration_s = duration_s;
  info.stop = rec.stop;
  info.track = !args.track.empty();
  info.track_offset_s = args.track_offset_s;
  if (info.track) track_text = read_whole(args.track, "track file");
  lab::write_recording_files(dir, rec.bytes, info,
                             info.scenario
                                 ? std::optional<std::string>(read_whole(args.scenario, "scenario"))
                                 : std::nullopt,
                             track_text);

  lab::RecordingSettings settings;
  settings.scenario = scenario;
  settings.duration_s = duration_s;
  settings.stop = rec.stop;
  if (info.track) settings.track = lab::read_track_csv(args.track, args.track_offset_s);
  decode_into(dir, rec.bytes, settings);
}

void add_record_command(CLI::App& app) {
  auto args = std::make_shared<RecordArgs>();
  CLI::App* cmd = app.add_subcommand(
      "record",
      "Record a run of the real robot over its serial port; write DIR/serial.bin and the files "
      "`run` writes, the pose dead-reckoned (docs/lab.md)");
  cmd->add_option("port", args->port,
                  "Serial port of the Mega (e.g. /dev/ttyACM0), or the pty "
                  "`hribench fil --pty` prints")
      ->required();
  cmd->add_option("scenario", args->scenario,
                  "Scenario file (YAML): the Config sent, the platform, the people's radii and "
                  "the duration (default: built-in defaults, Algorithm 1, until Ctrl-C)");
  add_override_options(*cmd, args->overrides);
  cmd->add_option("--duration", args->duration_s,
                  "Stop when the robot's clock is S s past its Start frame (default: the "
                  "scenario's duration_s)")
      ->check(CLI::Range(0.001, 3600.0));
  cmd->add_option("--out", args->out,
                  "Output directory (default: out/<scenario>-<algorithm>-robot)")
      ->check(kNonEmpty);
  cmd->add_option("--track", args->track,
                  "Tracked positions, CSV t_s,body,x_m,y_m (body robot, person1, ...): "
                  "clearances and contacts are computed from them")
      ->check(kNonEmpty);
  cmd->add_option("--track-offset-s", args->track_offset_s,
                  "The track's time of the robot's Start frame, s (default 0: the track's "
                  "t = 0 is Start)");
  cmd->add_option("--hello-timeout-s", args->hello_timeout_s,
                  "Longest wait for the firmware's Hello after opening the port, s")
      ->check(CLI::Range(0.1, 60.0));
  cmd->callback([args] { record(*args); });
}

const CommandRegistration kRegistration{45, add_record_command};

}  // namespace
}  // namespace hribench::cli
