// The command table behind CommandRegistration.
#include "commands.h"

#include <algorithm>

namespace hribench::cli {
namespace {

// A function-local static: registrations run during static initialisation, in an order
// across files the language leaves open, so the table must exist before the first one.
std::vector<CommandEntry>& table() {
  static std::vector<CommandEntry> entries;
  return entries;
}

}  // namespace

CommandRegistration::CommandRegistration(int order, AddCommand add) {
  std::vector<CommandEntry>& entries = table();
  entries.push_back({order, add});
  std::stable_sort(entries.begin(), entries.end(),
                   [](const CommandEntry& a, const CommandEntry& b) { return a.order < b.order; });
}

const std::vector<CommandEntry>& registered_commands() {
  return table();
}

}  // namespace hribench::cli
