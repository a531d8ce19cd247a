// hribench drive --table3 [--out DIR] [--primitive NAME] [--scenario FILE]
// hribench drive --primitive NAME --ms T [--scenario FILE]
// The paper's speed experiment (section III-A) in the simulator.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/io/files.h"
#include "hribench/plot/figure_report.h"
#include "hribench/repro/drive.h"

namespace hribench::cli {
namespace {

/// Longest drive --ms accepts, ms: ten minutes.
constexpr double kMaxDriveMs = 600'000.0;

struct DriveArgs {
  bool table3 = false;
  std::string primitive;
  std::optional<double> ms;
  std::string out;
  std::string scenario;
};

void drive(const DriveArgs& args) {
  // check everything before anything is written
  if (!args.table3 && args.primitive.empty()) {
    throw CommandError(kBadInput, "drive: give --table3, or --primitive NAME --ms T");
  }
  std::optional<controller::Primitive> primitive;
  if (!args.primitive.empty()) {
    primitive = repro::find_primitive(args.primitive);
    if (!primitive) {
      throw CommandError(kBadInput, fmt::format("--primitive: unknown primitive '{}' (Table I: {})",
                                                args.primitive, repro::primitive_names()));
    }
  }
  if (args.table3 && args.ms) {
    throw CommandError(kBadInput, "--ms: --table3 takes its drive times from Table III");
  }
  if (!args.table3 && !args.ms) throw CommandError(kBadInput, "--primitive needs --ms T");
  if (args.ms && !(*args.ms > 0.0 && *args.ms <= kMaxDriveMs)) {
    throw CommandError(kBadInput, fmt::format("--ms: drive time must be in (0, {:.0f}] ms, got {}",
                                              kMaxDriveMs, *args.ms));
  }
  if (!args.table3 && !args.out.empty()) {
    throw CommandError(kBadInput, "--out: only --table3 writes files");
  }
  sim::PlatformSpec platform;
  if (!args.scenario.empty()) platform = load_scenario(args.scenario, {}).platform;

  if (!args.table3) {
    const repro::DriveResult r = repro::drive_primitive(platform, *primitive, *args.ms / 1000.0);
    const auto& row = controller::kPrimitives[static_cast<uint8_t>(*primitive)];
    fmt::print(
        "{} for {:g} ms (wheels {:+d} {:+d} {:+d}): moved {:.2f} cm at heading {:.1f} deg "
        "(Table I: {} deg), dx {:+.2f} cm, dy {:+.2f} cm, rotation {:.3f} deg\n",
        row.name, *args.ms, row.wheel[0], row.wheel[1], row.wheel[2], r.distance_m * 100.0,
        r.heading_deg, row.heading_deg, r.displacement_m.x() * 100.0, r.displacement_m.y() * 100.0,
        r.rotation_deg);
    return;
  }

  const controller::Primitive p = primitive.value_or(controller::Primitive::kMinusN);
  const std::filesystem::path dir = args.out.empty() ? "out/table3" : args.out;
  const std::vector<repro::Table3Result> rows = repro::reproduce_table3(platform, p);
  std::filesystem::create_directories(dir);
  io::write_file_atomic(dir / "table3.csv", repro::table3_csv(rows));
  const plot::FigureFiles fig =
      repro::draw_table3_figure(dir / "table3", "table3.csv", platform, p);

  fmt::print("Table III in simulation, primitive {} (top speed {:.4f} m/s, spin-up {:.0f} ms):\n",
             controller::kPrimitives[static_cast<uint8_t>(p)].name, platform.top_speed_mps,
             platform.spin_up_tau_s * 1000.0);
  fmt::print("{:>4} {:>7} {:>11} {:>9} {:>8}\n", "test", "dt_ms", "paper_dd_cm", "sim_dd_cm",
             "diff_cm");
  double worst = 0.0;
  for (const auto& r : rows) {
    fmt::print("{:>4} {:>7.0f} {:>11.1f} {:>9.2f} {:>+8.2f}\n", r.test, r.dt_ms, r.paper_dd_cm,
               r.sim_dd_cm, r.diff_cm);
    worst = std::max(worst, std::abs(r.diff_cm));
  }
  fmt::print("largest |diff| {:.2f} cm\nWrote:\n  {}\n", worst, (dir / "table3.csv").string());
  plot::print_figure_files(fig);
}

void add_drive_command(CLI::App& app) {
  auto args = std::make_shared<DriveArgs>();
  CLI::App* cmd = app.add_subcommand(
      "drive",
      "Drive the simulated base on a Table I primitive: --table3 repeats the paper's speed "
      "experiment (DIR/table3.csv and a figure); --primitive NAME --ms T prints one drive");
  cmd->add_flag("--table3", args->table3,
                "Drive each of Table III's drive times and compare with the paper's distances");
  cmd->add_option("--primitive", args->primitive,
                  "Table I primitive: " + repro::primitive_names() + " (--table3 default: -N)");
  cmd->add_option("--ms", args->ms, "Drive time, ms (with --primitive)");
  cmd->add_option("--out", args->out, "Output directory of --table3 (default: out/table3)");
  cmd->add_option("--scenario", args->scenario,
                  "Take the platform constants from this scenario file (default: built-in)");
  cmd->callback([args] { drive(*args); });
}

const CommandRegistration kRegistration{30, add_drive_command};

}  // namespace
}  // namespace hribench::cli
