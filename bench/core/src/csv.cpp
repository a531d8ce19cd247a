#include "hribench/core/csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "hribench/core/text_input.h"

namespace hribench::core {
namespace {

/// The most characters of a field that a message repeats.
constexpr size_t kEchoChars = 20;

/// `field` as a message repeats it: a 309-digit number is cut short.
std::string echo(const std::string& field) {
  if (field.size() <= kEchoChars) return field;
  return field.substr(0, kEchoChars) + "... (" + std::to_string(field.size()) + " characters)";
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// Splits a line at commas into trimmed fields and the 1-based column where each starts.
void split(const std::string& line, std::vector<std::string>& fields, std::vector<int>& columns) {
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const std::string raw = line.substr(start, comma - start);
    const size_t lead = std::min(raw.find_first_not_of(" \t\r"), raw.size());
    fields.push_back(trim(raw));
    columns.push_back(static_cast<int>(start + lead) + 1);
    if (comma == std::string::npos) return;
    start = comma + 1;
  }
}

}  // namespace

std::optional<size_t> CsvTable::find(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
}

size_t CsvTable::require(const std::string& name, const std::string& why) const {
  if (auto i = find(name)) return *i;
  std::string have;
  // at most 20 names, each cut short: a hostile header may hold thousands
  for (size_t i = 0; i < header.size() && i < 20; ++i) have += (i ? ", " : "") + echo(header[i]);
  if (header.size() > 20) have += fmt::format(" and {} more", header.size() - 20);
  throw CsvError(source, header_line, 1,
                 fmt::format("no column '{}' in the header{} (columns: {})", name,
                             why.empty() ? "" : ", " + why, have));
}

std::optional<double> CsvTable::number_or_empty(size_t row, size_t col) const {
  const std::string& field = rows[row][col];
  if (field.empty()) return std::nullopt;
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw CsvError(source, lines[row], columns[row][col],
                   fmt::format("column '{}': '{}' is not a number", header[col], echo(field)));
  }
  if (std::fabs(value) > kMaxCsvMagnitude) {
    throw CsvError(source, lines[row], columns[row][col],
                   fmt::format("column '{}': {} is out of range (no value the bench reads is "
                               "larger than 1e9 in magnitude)",
                               header[col], echo(field)));
  }
  return value;
}

double CsvTable::number(size_t row, size_t col) const {
  if (auto v = number_or_empty(row, col)) return *v;
  throw CsvError(source, lines[row], columns[row][col],
                 fmt::format("column '{}' is empty", header[col]));
}

CsvTable parse_csv(const std::string& raw, const std::string& source) {
  CsvTable table;
  table.source = source;
  std::string text;
  try {
    text = checked_text(raw, source, "CSV table");
  } catch (const InputError& e) {
    throw CsvError(e.file(), e.line(), e.column(), e.message());
  }
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (const size_t q = line.find('"'); q != std::string::npos) {
      throw CsvError(source, line_no, static_cast<int>(q) + 1,
                     "quoted fields are not supported: write plain numbers and names");
    }
    std::vector<std::string> fields;
    std::vector<int> columns;
    split(line, fields, columns);
    if (table.header.empty()) {
      for (size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].empty()) {
          throw CsvError(source, line_no, columns[i], "empty column name in the header");
        }
        for (size_t j = 0; j < i; ++j) {
          if (fields[j] == fields[i]) {
            throw CsvError(source, line_no, columns[i],
                           fmt::format("column '{}' appears twice in the header", echo(fields[i])));
          }
        }
      }
      table.header = std::move(fields);
      table.header_columns = std::move(columns);
      table.header_line = line_no;
      continue;
    }
    if (fields.size() != table.header.size()) {
      // point at the first extra field, or at the end of a short line
      const int col = fields.size() > table.header.size()
                          ? columns[table.header.size()]
                          : static_cast<int>(line.find_last_not_of(" \t\r") + 2);
      throw CsvError(
          source, line_no, col,
          fmt::format("{} field(s), but the header has {}", fields.size(), table.header.size()));
    }
    table.rows.push_back(std::move(fields));
    table.columns.push_back(std::move(columns));
    table.lines.push_back(line_no);
  }
  if (table.header.empty()) throw CsvError(source, 0, 0, "empty file: no header row");
  return table;
}

CsvTable read_csv_file(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path, kMaxCsvBytes, "CSV table");
  } catch (const InputError& e) {
    throw CsvError(e.file(), e.line(), e.column(), e.message());
  }
  return parse_csv(text, path);
}

}  // namespace hribench::core
