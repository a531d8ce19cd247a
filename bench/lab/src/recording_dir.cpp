#include "hribench/lab/recording_dir.h"

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "hribench/io/files.h"

namespace hribench::lab {

void write_recording_files(const std::filesystem::path& dir, const std::string& bytes,
                           const RecordingInfo& info,
                           const std::optional<std::string>& scenario_text,
                           const std::optional<std::string>& track_text) {
  std::filesystem::create_directories(dir);
  io::write_file_atomic(dir / "serial.bin", bytes, io::Durability::kSynced);
  if (scenario_text) io::write_file_atomic(dir / "scenario.yaml", *scenario_text);
  if (track_text) io::write_file_atomic(dir / "track.csv", *track_text);
  nlohmann::ordered_json j;
  j["port"] = info.port;
  j["algorithm"] = info.algorithm.empty() ? nlohmann::ordered_json(nullptr)
                                          : nlohmann::ordered_json(info.algorithm);
  j["seed"] = info.seed ? nlohmann::ordered_json(*info.seed) : nlohmann::ordered_json(nullptr);
  j["params"] = info.params;
  j["scenario"] =
      info.scenario ? nlohmann::ordered_json("scenario.yaml") : nlohmann::ordered_json(nullptr);
  j["duration_s"] = info.duration_s;
  j["stopped"] = stop_name(info.stop);
  j["track"] = info.track ? nlohmann::ordered_json("track.csv") : nlohmann::ordered_json(nullptr);
  j["track_offset_s"] = info.track_offset_s;
  io::write_file_atomic(dir / "recording.json", j.dump(2) + "\n");
}

RecordingInfo read_recording_info(const std::filesystem::path& path) {
  const std::string source = path.string();
  const std::optional<std::string> text = io::read_file(path);
  if (!text) {
    throw core::InputError(source, 0, 0,
                           "cannot read it (a recording's directory holds serial.bin and "
                           "recording.json side by side)");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::parse_error& e) {
    throw core::InputError(source, 0, 0, fmt::format("not JSON: {}", e.what()));
  }
  RecordingInfo info;
  try {
    info.port = j.at("port").get<std::string>();
    if (!j.at("algorithm").is_null()) info.algorithm = j.at("algorithm").get<std::string>();
    if (!j.at("seed").is_null()) info.seed = j.at("seed").get<uint64_t>();
    // recordings from before --param have no "params"
    if (j.contains("params")) info.params = j.at("params").get<std::vector<std::string>>();
    info.scenario = !j.at("scenario").is_null();
    info.duration_s = j.at("duration_s").get<double>();
    const std::string stopped = j.at("stopped").get<std::string>();
    const std::optional<StopReason> stop = find_stop(stopped);
    if (!stop)
      throw core::InputError(source, 0, 0, fmt::format("unknown 'stopped': '{}'", stopped));
    info.stop = *stop;
    info.track = !j.at("track").is_null();
    info.track_offset_s = j.at("track_offset_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(source, 0, 0, fmt::format("bad recording.json: {}", e.what()));
  }
  return info;
}

}  // namespace hribench::lab
