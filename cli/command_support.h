// Pieces the subcommands share: loading a scenario with command-line overrides, the
// default output directory, the one-line report of a run. (The report of a figure is
// plot::print_figure_files, hribench/plot/figure_report.h.)
#ifndef HRIBENCH_CLI_COMMAND_SUPPORT_H_
#define HRIBENCH_CLI_COMMAND_SUPPORT_H_

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "hribench/core/scenario.h"
#include "hribench/core/world_driver.h"

namespace hribench::cli {

/// --algorithm, --seed and --param, which replace the scenario's own choice.
struct ScenarioOverrides {
  std::string algorithm;            ///< Empty: the scenario's.
  std::optional<uint64_t> seed;     ///< Unset: the scenario's.
  std::vector<std::string> params;  ///< --param NAME=VALUE, in order; applied after --algorithm.
};

/// A seed given on the command line: a decimal integer in [0, 2^64 - 1], digits only (no
/// sign, no 0x, no spaces); nullopt otherwise.
std::optional<uint64_t> parse_seed(std::string_view text);

/// Refuses an empty value ("--out ''"), which would otherwise read as "not given".
extern const CLI::Validator kNonEmpty;

/// Adds --algorithm NAME, --seed N and --param NAME=VALUE (repeatable) to a subcommand.
/// --seed is read by parse_seed; a malformed seed or an empty --algorithm is a command-line
/// error (exit status 2); a bad --param is a core::InputError (status 2) when applied.
void add_override_options(CLI::App& cmd, ScenarioOverrides& overrides);

/// Loads and validates a scenario and applies the overrides. A bad file throws
/// core::ScenarioError and a bad override CommandError(kBadInput), before anything is
/// written.
core::Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides);

/// Applies the overrides to a scenario; an unknown algorithm throws CommandError(kBadInput),
/// a bad --param core::InputError, and a parameter of the file that the --algorithm chosen
/// does not declare core::InputError naming the file.
void apply_overrides(core::Scenario& scenario, const ScenarioOverrides& overrides);

/// out/<scenario-name>-<algorithm>.
std::filesystem::path default_run_dir(const core::Scenario& scenario);

/// Prints "DIR: N contacts, min clearance X m, ..." for a finished run.
void print_run_line(const std::filesystem::path& dir, const core::RunOutput& run);

}  // namespace hribench::cli

#endif  // HRIBENCH_CLI_COMMAND_SUPPORT_H_
