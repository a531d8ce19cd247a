// The `hribench` subcommands. Each *_command.cpp defines one static CommandRegistration;
// main() adds every registered command to the app in `order`. A command runs from its
// callback and reports failure by throwing CommandError; bad input found by the libraries
// (core::InputError: a scenario, sweep, CSV, results file or firmware) is left to main(),
// which reports every such error alike: "hribench: FILE:LINE:COLUMN: MESSAGE", status 2.
#ifndef HRIBENCH_CLI_COMMANDS_H_
#define HRIBENCH_CLI_COMMANDS_H_

#include <stdexcept>
#include <string>
#include <vector>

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

/// Exit status for bad input (core::InputError, bad arguments).
constexpr int kBadInput = 2;

/// Adds one subcommand (its options and callback) to the app.
using AddCommand = void (*)(CLI::App& app);

/// One entry of the command table.
struct CommandEntry {
  int order;       ///< Position in `hribench --help`: smaller first.
  AddCommand add;  ///< Registers the subcommand.
};

/// Registers a command at static-initialisation time. A file-local object per command keeps
/// each command in its own file: adding one touches no shared list.
struct CommandRegistration {
  CommandRegistration(int order, AddCommand add);
};

/// Every registered command, sorted by order.
const std::vector<CommandEntry>& registered_commands();

}  // namespace hribench::cli

#endif  // HRIBENCH_CLI_COMMANDS_H_
