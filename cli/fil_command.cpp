// hribench fil FIRMWARE.elf SCENARIO.yaml [--algorithm NAME] [--seed N] [--out DIR] [--pty]
//
// Runs the firmware binary on simavr against the scenario's world and writes the same
// trace.csv, summary.json and events.csv as `hribench run`. Built only when the FIL
// library is (it needs libsimavr): cli/CMakeLists.txt adds it then.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/core/run_dir.h"
#include "hribench/fil/fil_runner.h"
#include "hribench/fil/pty_link.h"

namespace hribench::cli {
namespace {

struct FilArgs {
  std::string firmware;
  std::string scenario;
  ScenarioOverrides overrides;
  std::string out;
  bool pty = false;
};

void run_fil_command(const FilArgs& args) {
  // everything is checked and the run finished before the output directory is touched
  const core::Scenario scenario = load_scenario(args.scenario, args.overrides);
  const std::filesystem::path dir =
      args.out.empty() ? std::filesystem::path(default_run_dir(scenario).string() + "-fil")
                       : std::filesystem::path(args.out);
  fil::FilOptions options;
  std::unique_ptr<fil::PtyLink> pty;
  if (args.pty) {
    pty = std::make_unique<fil::PtyLink>();
    options.pty = pty.get();
    // the path first and alone on its line: scripts and tests read it from here
    fmt::print("{}\n", pty->path());
    fmt::print("  fil: UART0 on {}; the AVR starts when a program opens it (hribench record)\n",
               pty->path());
    std::fflush(stdout);
  }
  const fil::FilOutput result = fil::run_fil(scenario, args.firmware, options);
  core::write_run_dir(dir, result.run);
  print_run_line(dir, result.run);
  const fil::FilStats& s = result.stats;
  fmt::print(
      "  firmware: boot {:.3f} s, {} telemetry frames ({} rejected, {} dropped), {} echo "
      "mismatches\n",
      s.boot_s, s.frames, s.rejected_frames, s.dropped_frames, s.ping_mismatches);
  // why the firmware started, and why it started again (docs/faults.md)
  std::string causes;
  for (const uint8_t cause : s.reset_causes) {
    causes +=
        (causes.empty() ? "" : ", ") + std::string(controller::telemetry::reset_cause_name(cause));
  }
  fmt::print("  resets: {} during the run; reset causes: {}; config {}\n", s.resets,
             causes.empty() ? "none seen" : causes,
             s.config_from_host ? "from the host" : "the firmware's defaults");
}

void add_fil_command(CLI::App& app) {
  auto args = std::make_shared<FilArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fil",
      "Run the firmware ELF in the loop on simavr; write the same files as `run` (docs/fil.md)");
  cmd->add_option("firmware", args->firmware,
                  "Firmware ELF (the build writes firmware/mega2560/hribench-firmware.elf)")
      ->required();
  cmd->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  add_override_options(*cmd, args->overrides);
  cmd->add_option("--out", args->out, "Output directory (default: out/<scenario>-<algorithm>-fil)")
      ->check(kNonEmpty);
  cmd->add_flag("--pty", args->pty,
                "Expose UART0 as a pseudo-terminal (its path is printed first) for `hribench "
                "record`: the AVR starts when the port is opened and takes the Config sent "
                "over it");
  cmd->callback([args] { run_fil_command(*args); });
}

const CommandRegistration kRegistration{40, add_fil_command};

}  // namespace
}  // namespace hribench::cli
