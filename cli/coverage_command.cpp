// hribench coverage [--radius-m R] [--clearance-m D] [--json] [--out DIR] [--scenario FILE]:
// where around the robot a person is seen by at least one sensor.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/io/files.h"
#include "hribench/plot/figure_report.h"
#include "hribench/repro/coverage.h"

namespace hribench::cli {
namespace {

struct CoverageArgs {
  double radius_m = 0.2;
  std::optional<double> clearance_m;
  bool json = false;
  std::string out;
  std::string scenario;
};

void coverage(const CoverageArgs& args) {
  // check everything before anything is written
  if (!(args.radius_m > 0.0 && args.radius_m <= 2.0)) {
    throw CommandError(kBadInput,
                       fmt::format("--radius-m: must be in (0, 2] m, got {}", args.radius_m));
  }
  core::Scenario scenario;  // the built-in robot unless a scenario is given
  if (!args.scenario.empty()) scenario = load_scenario(args.scenario, {});
  // default: the distance the algorithm reacts at, else the scenario's scoring distance
  const std::optional<int32_t> threshold_mm = scenario.param("safe_distance_mm");
  const double d_m = args.clearance_m.value_or(threshold_mm ? *threshold_mm / 1000.0
                                                            : scenario.metrics.safe_distance_m);
  if (!(d_m >= 0.0 && d_m <= scenario.sensors.max_range_m)) {
    throw CommandError(kBadInput, fmt::format("--clearance-m: must be in [0, {}] m, got {}",
                                              scenario.sensors.max_range_m, d_m));
  }
  const std::filesystem::path dir = args.out.empty() ? "out/coverage" : args.out;

  repro::SensorCoverage cov(scenario.platform, scenario.sensors, args.radius_m);
  const repro::CoverageRing ring = cov.ring(d_m);
  const nlohmann::ordered_json j = repro::coverage_json(cov, ring);
  std::filesystem::create_directories(dir);
  io::write_file_atomic(dir / "coverage.json", j.dump(2) + "\n");
  const plot::FigureFiles fig = repro::draw_coverage_figure(dir / "coverage", cov, ring);

  if (args.json) {
    fmt::print("{}\n", j.dump(2));
    fmt::print(stderr, "hribench: wrote {} and {}\n", (dir / "coverage.json").string(),
               fig.drawn ? fig.png.string() : fig.script.string());
    if (!fig.drawn) fmt::print(stderr, "hribench: {}\n", fig.problem);
    return;
  }
  fmt::print(
      "A person of radius {:.2f} m with {:.2f} m clearance (rim to body) is seen by at least one "
      "of the six sensors at {:.1f} % of bearings; largest unseen gap {:.2f} deg.\n",
      args.radius_m, d_m, 100.0 * ring.covered_fraction, ring.largest_gap_deg);
  fmt::print("Unseen bearings (deg, CCW from forward):");
  for (const auto& g : ring.gaps) {
    fmt::print(" [{:.2f}, {:.2f}]", g.from_deg, std::fmod(g.from_deg + g.width_deg, 360.0));
  }
  fmt::print("\nEvery bearing is seen up to {:.3f} m of clearance.\n",
             j["full_coverage_below_m"].get<double>());
  fmt::print("Wrote:\n  {}\n", (dir / "coverage.json").string());
  plot::print_figure_files(fig, ", coverage-grid.dat, coverage-ring.csv");
}

void add_coverage_command(CLI::App& app) {
  auto args = std::make_shared<CoverageArgs>();
  CLI::App* cmd = app.add_subcommand(
      "coverage",
      "Map where the six sensors see a person, over bearing and clearance, with the "
      "simulator's own sonar model: a polar heat map and covered_fraction / largest_gap_deg");
  cmd->add_option("--radius-m", args->radius_m, "Person's radius, m")->capture_default_str();
  cmd->add_option("--clearance-m", args->clearance_m,
                  "Rim-to-body clearance of the circle summarised, m (default: the safe "
                  "distance, 0.5)");
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object on stdout");
  cmd->add_option("--out", args->out, "Output directory (default: out/coverage)");
  cmd->add_option("--scenario", args->scenario,
                  "Take the sensor geometry and safe distance from this scenario file");
  cmd->callback([args] { coverage(*args); });
}

const CommandRegistration kRegistration{34, add_coverage_command};

}  // namespace
}  // namespace hribench::cli
