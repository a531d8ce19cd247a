#include "hribench/core/input_error.h"

#include <utility>

#include <fmt/format.h>

namespace hribench::core {
namespace {

/// "FILE:LINE:COLUMN: MESSAGE" with the unknown parts left out.
std::string where_and_what(const std::string& file, int line, int column,
                           const std::string& message) {
  if (file.empty()) return message;
  if (line <= 0) return fmt::format("{}: {}", file, message);
  if (column <= 0) return fmt::format("{}:{}: {}", file, line, message);
  return fmt::format("{}:{}:{}: {}", file, line, column, message);
}

}  // namespace

InputError::InputError(std::string file, int line, int column, std::string message)
    : std::runtime_error(where_and_what(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(std::move(message)) {}

}  // namespace hribench::core
