// One error type for every bad input the bench reads: a scenario or sweep file, a CSV
// table, a sweep's results, a firmware. The command line catches it once, at its edge, and
// reports what() with exit status 2; the libraries only throw it.
#ifndef HRIBENCH_CORE_INPUT_ERROR_H_
#define HRIBENCH_CORE_INPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace hribench::core {

/// Bad input. what() is "FILE:LINE:COLUMN: MESSAGE"; ":COLUMN" is left out when the column
/// is 0, ":LINE:COLUMN" when the line is 0 (the whole file is at fault), and "FILE: " when
/// no file is at fault (the message then says what is).
class InputError : public std::runtime_error {
 public:
  /// `line` and `column` are 1-based, 0 when unknown; `file` may be empty.
  InputError(std::string file, int line, int column, std::string message);
  const std::string& file() const { return file_; }  ///< As given; may be empty.
  int line() const { return line_; }                 ///< 1-based; 0 when unknown.
  int column() const { return column_; }             ///< 1-based; 0 when unknown.
  /// The message without the position.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_, column_;
  std::string message_;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_INPUT_ERROR_H_
