#include "command_support.h"

#include <algorithm>
#include <charconv>
#include <cstring>

#include <fmt/format.h>

#include "commands.h"
#include "hribench/controller/algorithms.h"
#include "hribench/core/robot_params.h"
#include "hribench/core/scenario_yaml.h"

namespace hribench::cli {

std::optional<uint64_t> parse_seed(std::string_view text) {
  // from_chars alone would accept a prefix ("12abc") and a leading minus for signed types;
  // digits only, all of them consumed, and no wrap past 2^64 - 1
  if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

const CLI::Validator kNonEmpty(
    [](const std::string& value) {
      return value.empty() ? std::string("must not be empty") : std::string();
    },
    "NONEMPTY");

namespace {

const CLI::Validator kSeed(
    [](const std::string& value) {
      return parse_seed(value) ? std::string()
                               : fmt::format("expected a decimal integer from 0 to {}, got '{}'",
                                             UINT64_MAX, value);
    },
    "UINT64");

}  // namespace

void add_override_options(CLI::App& cmd, ScenarioOverrides& overrides) {
  // The names' column is as wide as the longest registered name (a user's algorithm can be
  // longer than the built-ins), so every description starts in one column.
  size_t width = 0;
  for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
    width = std::max(
        width, std::strlen(controller::algorithm_name(static_cast<controller::AlgorithmId>(i))));
  }
  std::string names;
  for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
    const auto id = static_cast<controller::AlgorithmId>(i);
    names += fmt::format("\n  {:<{}}  {}", controller::algorithm_name(id), width,
                         controller::algorithm_description(id));
  }
  cmd.add_option("--algorithm", overrides.algorithm,
                 "Algorithm to run instead of the scenario's:" + names)
      ->check(kNonEmpty);
  cmd.add_option_function<std::string>(
         "--seed", [&overrides](const std::string& text) { overrides.seed = parse_seed(text); },
         "Seed of the run's random stream, a decimal integer (default: the scenario's)")
      ->check(kSeed);
  cmd.add_option("--param", overrides.params,
                 "Set a parameter of the algorithm, NAME=VALUE in the unit its name ends with "
                 "(e.g. safe_distance_mm=600), or a choice's name; repeatable; replaces "
                 "robot.params.NAME of the scenario. `hribench algorithms` lists them")
      ->check(kNonEmpty)
      ->allow_extra_args(false)  // one NAME=VALUE per --param: a scenario after it stays one
      ->type_name("NAME=VALUE");
}

core::Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides) {
  core::Scenario scenario = core::load_scenario_file(path);
  apply_overrides(scenario, overrides);
  return scenario;
}

void apply_overrides(core::Scenario& scenario, const ScenarioOverrides& overrides) {
  if (!overrides.algorithm.empty()) {
    controller::AlgorithmId id;
    if (!controller::find_algorithm(overrides.algorithm.c_str(), &id)) {
      const std::vector<std::string_view> names = core::algorithm_names();
      throw CommandError(kBadInput,
                         fmt::format("--algorithm: unknown algorithm '{}' {}", overrides.algorithm,
                                     core::expected_list(overrides.algorithm, names)));
    }
    const std::vector<std::string> dropped = core::switch_algorithm(scenario.robot, id);
    if (!dropped.empty()) {
      fmt::print(stderr, "note: {} does not declare {} (set in the scenario); not used\n",
                 overrides.algorithm, fmt::join(dropped, ", "));
    }
  }
  if (overrides.seed) scenario.seed = *overrides.seed;
  for (const std::string& p : overrides.params) core::apply_param_override(scenario.robot, p);
  // the file's parameters must fit the algorithm now chosen: say so before any run
  (void)scenario.params();
}

std::filesystem::path default_run_dir(const core::Scenario& scenario) {
  return std::filesystem::path("out") /
         fmt::format("{}-{}", scenario.name, controller::algorithm_name(scenario.robot.algorithm));
}

void print_run_line(const std::filesystem::path& dir, const core::RunOutput& run) {
  const core::Summary& s = run.summary;
  fmt::print(
      "{}: {} {} seed {}: min clearance {:.3f} m, {} contact(s), {} arm reaction(s), "
      "{} base move(s), mean latency {}\n",
      dir.string(), run.scenario, run.algorithm, run.seed, s.min_clearance_m, s.contacts,
      s.arm_reactions, s.base_moves,
      s.reaction_latency_s ? fmt::format("{:.3f} s", *s.reaction_latency_s) : "n/a");
}

}  // namespace hribench::cli
