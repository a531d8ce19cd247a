// The `hribench` subcommands. Each add_* registers one subcommand on the app; the command
// runs from its callback and reports failure by throwing CommandError.
#ifndef HRIBENCH_CLI_COMMANDS_H_
#define HRIBENCH_CLI_COMMANDS_H_

#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace hribench::cli {

/// A failure to report as "hribench: MESSAGE" with exit status `status`.
class CommandError : public std::runtime_error {
 public:
  CommandError(int status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

/// Exit status for bad input (scenario errors, bad arguments).
constexpr int kBadInput = 2;

void add_run_command(CLI::App& app);

}  // namespace hribench::cli

#endif  // HRIBENCH_CLI_COMMANDS_H_
