// hribench flash [--port PORT] [--elf FILE] [--dry-run]
//
// Uploads the firmware ELF to the Mega 2560 through its bootloader with avrdude
// (docs/lab.md). Without --port it takes the one /dev/ttyACM* or /dev/ttyUSB* there is; a
// dry run only prints the avrdude line, and needs no board for it.
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/core/input_error.h"
#include "hribench/io/files.h"
#include "hribench/lab/flash.h"

namespace hribench::cli {
namespace {

namespace fs = std::filesystem;

/// Exit status when the board, its port or avrdude let the upload down.
constexpr int kFlashFailed = 1;

struct FlashArgs {
  std::string port;
  std::string elf;
  bool dry_run = false;
  double timeout_s = 120.0;
};

// The ELF the build writes beside this binary (the binary sits at the top of the build
// tree, the firmware in firmware/mega2560/, as README and scripts/record-outputs expect).
fs::path default_elf() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return (ec ? fs::path(".") : self.parent_path()) / "firmware" / "mega2560" /
         "hribench-firmware.elf";
}

/// What a dry run prints in place of a port it cannot choose.
constexpr const char* kPortPlaceholder = "PORT";

/// The port to upload through: `given`, else the one serial port there is. A dry run needs
/// no board: without one port to take, it says why on stderr and puts PORT in the line.
fs::path choose_port(const std::string& given, bool dry_run) {
  if (!given.empty()) return given;
  const std::vector<fs::path> ports = lab::find_serial_ports();
  if (dry_run && ports.size() != 1) {
    fmt::print(stderr, "hribench: {}; the line says {} in its place (give --port PORT)\n",
               ports.empty() ? "no serial port found (looked for /dev/ttyACM* and /dev/ttyUSB*)"
                             : "several serial ports",
               kPortPlaceholder);
    return kPortPlaceholder;
  }
  if (ports.empty()) {
    throw CommandError(kFlashFailed,
                       "no serial port found (looked for /dev/ttyACM* and /dev/ttyUSB*): plug "
                       "the Mega in by USB, or give --port PORT");
  }
  if (ports.size() > 1) {
    std::vector<std::string> names;
    for (const fs::path& p : ports) names.push_back(p.string());
    throw CommandError(kFlashFailed, fmt::format("several serial ports: {}; give --port PORT",
                                                 fmt::join(names, ", ")));
  }
  return ports.front();
}

void flash(const FlashArgs& args) {
  // the ELF first: a wrong file is bad input, whatever the board does
  const fs::path elf = args.elf.empty() ? default_elf() : fs::path(args.elf);
  const std::optional<std::string> head = io::read_file(elf);
  if (!head) {
    throw core::InputError(elf.string(), 0, 0,
                           args.elf.empty()
                               ? "cannot read the firmware (build it: the build writes it "
                                 "when gcc-avr is installed; or give --elf FILE)"
                               : "cannot read the firmware");
  }
  if (head->compare(0, 4,
                    "\x7f"
                    "ELF") != 0) {
    throw core::InputError(elf.string(), 0, 0, "not an ELF file (give the firmware's .elf)");
  }
  const fs::path port = choose_port(args.port, args.dry_run);
  const std::vector<std::string> arguments = lab::avrdude_arguments(port, elf);
  std::vector<std::string> line = {"avrdude"};
  line.insert(line.end(), arguments.begin(), arguments.end());
  if (args.dry_run) {
    fmt::print("{}\n", lab::shell_line(line));
    return;
  }
  if (const std::optional<std::string> problem = lab::port_problem(port)) {
    throw CommandError(kFlashFailed, *problem);
  }
  const std::optional<fs::path> avrdude = lab::find_on_path("avrdude");
  if (!avrdude) {
    throw CommandError(kFlashFailed,
                       "avrdude is not installed (Debian package avrdude; scripts/install-deps "
                       "installs it)");
  }
  fmt::print("{}\n", lab::shell_line(line));
  // avrdude can wait forever on a port whose other end has gone (a pty whose peer closed,
  // a board that hangs): a flash of this firmware takes seconds, so give up after a while
  const lab::ProgramResult result = lab::run_program(*avrdude, arguments, args.timeout_s);
  if (result.timed_out) {
    throw CommandError(kFlashFailed,
                       fmt::format("avrdude did not finish within {:g} s and was stopped: is {} "
                                   "a Mega 2560 with its bootloader, still plugged in? (give "
                                   "--timeout S for a slower upload)",
                                   args.timeout_s, port.string()));
  }
  if (result.status != 0) {
    throw CommandError(kFlashFailed,
                       result.status < 0
                           ? fmt::format("could not start {}", avrdude->string())
                           : fmt::format("avrdude failed (exit status {}); its messages "
                                         "are above",
                                         result.status));
  }
  fmt::print("{}: flashed {}\n", port.string(), elf.string());
}

void add_flash_command(CLI::App& app) {
  auto args = std::make_shared<FlashArgs>();
  CLI::App* cmd = app.add_subcommand(
      "flash",
      "Upload the firmware to the Mega 2560 with avrdude through its bootloader (docs/lab.md)");
  cmd->add_option("--port", args->port,
                  "Serial port (default: the one /dev/ttyACM* or /dev/ttyUSB* there is)")
      ->check(kNonEmpty);
  cmd->add_option("--elf", args->elf,
                  "Firmware ELF (default: firmware/mega2560/hribench-firmware.elf beside this "
                  "binary, which the build writes)")
      ->check(kNonEmpty);
  cmd->add_flag("--dry-run", args->dry_run,
                "Print the avrdude command line flash would run, and run nothing: no board, "
                "port or avrdude needed (without --port and one port to take, the line says "
                "PORT)");
  cmd->add_option("--timeout", args->timeout_s,
                  "Stop avrdude if it has not finished after this many seconds (default 120; "
                  "an upload takes about 10 s)")
      // CLI::Range lets NaN through (every comparison with it is false)
      ->check(CLI::Validator(
          [](std::string& text) {
            try {
              if (std::isfinite(std::stod(text))) return std::string();
            } catch (const std::exception&) {
            }
            return std::string("not a number of seconds: " + text);
          },
          "SECONDS"))
      ->check(CLI::Range(1.0, 3600.0));
  cmd->callback([args] { flash(*args); });
}

const CommandRegistration kRegistration{45, add_flash_command};

}  // namespace
}  // namespace hribench::cli
