// hribench: a test bench for safe human-robot interaction on a low-cost mobile robot.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "commands.h"
#include "hribench/core/input_error.h"
#include "hribench/core/version.h"
#include "hribench/io/files.h"

namespace {

/// Flushes stdout; false, with a message, when what the command printed did not all get
/// out (a full disk, a closed pipe, /dev/full): a command must not exit 0 then.
bool flush_stdout() {
  errno = 0;
  if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return true;
  const int err = errno;
  fmt::print(stderr, "hribench: error: cannot write to standard output: {}\n",
             err != 0 ? std::strerror(err) : "write error");
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  // a write beyond `ulimit -f` then fails with EFBIG and is reported, not a silent kill
  hribench::io::ignore_file_size_signal();
  CLI::App app{
      "hribench: simulate the paper's omnidirectional robot with its arm and six HC-SR04\n"
      "sensors, run safety algorithms against people walking at it, and score the runs."};
  app.set_version_flag("--version", hribench::core::kVersion);
  app.require_subcommand(1);
  for (const hribench::cli::CommandEntry& entry : hribench::cli::registered_commands()) {
    entry.add(app);
  }
  // CLI11 alone answers an unknown command with "A subcommand is required", which reads as if
  // none had been given: name it and list the commands instead
  if (argc >= 2 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      fmt::print(stderr, "hribench: unknown command '{}' (expected: {}); see hribench --help\n",
                 argv[1], names);
      return hribench::cli::kBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return hribench::cli::kBadInput;
  } catch (const hribench::cli::CommandError& e) {
    std::fflush(stdout);
    fmt::print(stderr, "hribench: {}\n", e.what());
    return e.status();
  } catch (const hribench::core::InputError& e) {
    // every bad input of every command (scenario, sweep, CSV, results, firmware) ends here,
    // thrown before the command wrote anything
    std::fflush(stdout);
    fmt::print(stderr, "hribench: {}\n", e.what());
    return hribench::cli::kBadInput;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    fmt::print(stderr, "hribench: error: {}\n", e.what());
    return 1;
  }
  return flush_stdout() ? 0 : 1;
}
