// Reading small CSV tables (trace.csv, measured speed tables): a header row naming the
// columns, then rows of fields. Errors name the file and line, for the edge to report.
#ifndef HRIBENCH_CORE_CSV_H_
#define HRIBENCH_CORE_CSV_H_

#include <optional>
#include <string>
#include <vector>

#include "hribench/core/input_error.h"

namespace hribench::core {

/// A bad table: an InputError ("FILE:LINE:COLUMN: MESSAGE", the unknown parts left out).
class CsvError : public InputError {
 public:
  using InputError::InputError;
};

/// Largest magnitude of a number read from a table (as core::kMaxMagnitude for YAML).
inline constexpr double kMaxCsvMagnitude = 1e9;

/// A parsed table: fields kept as text, numbers parsed on request.
struct CsvTable {
  std::string source;                          ///< File name, for messages.
  std::vector<std::string> header;             ///< Column names, trimmed.
  std::vector<std::vector<std::string>> rows;  ///< Fields, trimmed; every row has header.size().
  std::vector<int> lines;                      ///< 1-based file line of each row.
  std::vector<std::vector<int>> columns;       ///< 1-based character column of each field.
  std::vector<int> header_columns;             ///< 1-based character column of each name.
  int header_line = 0;                         ///< 1-based file line of the header.

  /// Index of column `name`, or nullopt.
  std::optional<size_t> find(const std::string& name) const;
  /// Index of column `name`; throws CsvError naming the header line when it is missing.
  /// `why` (e.g. "needed to fit the speed") is added to the message when not empty.
  size_t require(const std::string& name, const std::string& why = "") const;
  /// Field (row, col) as a finite number of magnitude at most kMaxCsvMagnitude; throws
  /// CsvError naming the row's line and column when it is not one. An empty field throws too; use
  /// number_or_empty for optional values.
  double number(size_t row, size_t col) const;
  /// Field (row, col) as a number, or nullopt when empty; throws when it is not a number.
  std::optional<double> number_or_empty(size_t row, size_t col) const;
};

/// Parses CSV text: comma separated, no quoting (none of our tables need it); blank lines
/// and lines starting with '#' are skipped; a row with the wrong number of fields, a quote
/// character or a repeated column name throws. The text is checked first (checked_text,
/// text_input.h): binary data and bytes that are not UTF-8 throw, a byte order mark is
/// dropped, CR-only line ends read as lines.
CsvTable parse_csv(const std::string& text, const std::string& source);

/// Reads and parses a CSV file of at most kMaxCsvBytes; a file that cannot be read or is
/// larger throws CsvError (line 0).
CsvTable read_csv_file(const std::string& path);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_CSV_H_
