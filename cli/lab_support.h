// What `record` and `replay` share: the scenario a recording is decoded against (a file, or
// the built-in lab defaults), the track, and decoding a recording into its run directory.
#ifndef HRIBENCH_CLI_LAB_SUPPORT_H_
#define HRIBENCH_CLI_LAB_SUPPORT_H_

#include <filesystem>
#include <optional>
#include <string>

#include "command_support.h"
#include "hribench/core/scenario.h"
#include "hribench/lab/recording.h"
#include "hribench/lab/recording_dir.h"

namespace hribench::cli {

/// The scenario at `path` with the overrides; with no path, the defaults of a scenario
/// (platform, sensors, Algorithm 1 unless overridden) named "lab", with nobody in it.
core::Scenario load_lab_scenario(const std::string& path, const ScenarioOverrides& overrides);

/// Decodes `bytes` against `settings` and writes the run's files into `dir` (beside the
/// recording files already there), then prints one line about it.
void decode_into(const std::filesystem::path& dir, const std::string& bytes,
                 const lab::RecordingSettings& settings);

}  // namespace hribench::cli

#endif  // HRIBENCH_CLI_LAB_SUPPORT_H_
