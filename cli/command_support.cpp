#include "command_support.h"

#include <fmt/format.h>

#include "commands.h"
#include "hribench/controller/algorithms.h"
#include "hribench/core/scenario_yaml.h"

namespace hribench::cli {

void add_override_options(CLI::App& cmd, ScenarioOverrides& overrides) {
  std::string names;
  for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
    const auto id = static_cast<controller::AlgorithmId>(i);
    names += fmt::format("\n  {:<11} {}", controller::algorithm_name(id),
                         controller::algorithm_description(id));
  }
  cmd.add_option("--algorithm", overrides.algorithm,
                 "Algorithm to run instead of the scenario's:" + names);
  cmd.add_option("--seed", overrides.seed,
                 "Seed of the run's random stream (default: the scenario's)");
}

core::Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides) {
  core::Scenario scenario = core::load_scenario_file(path);
  if (!overrides.algorithm.empty()) {
    controller::AlgorithmId id;
    if (!controller::find_algorithm(overrides.algorithm.c_str(), &id)) {
      const std::vector<std::string_view> names = core::algorithm_names();
      throw CommandError(kBadInput,
                         fmt::format("--algorithm: unknown algorithm '{}' {}", overrides.algorithm,
                                     core::expected_list(overrides.algorithm, names)));
    }
    scenario.robot.algorithm = id;
  }
  if (overrides.seed) scenario.seed = *overrides.seed;
  return scenario;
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
