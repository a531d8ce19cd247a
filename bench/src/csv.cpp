#include "hribench/bench/csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace hribench::bench {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string where(const std::string& source, int line) {
  return line > 0 ? fmt::format("{}:{}", source, line) : source;
}

}  // namespace

CsvError::CsvError(const std::string& source, int line, const std::string& message)
    : std::runtime_error(where(source, line) + ": " + message), line_(line) {}

std::optional<size_t> CsvTable::find(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
}

size_t CsvTable::require(const std::string& name) const {
  if (auto i = find(name)) return *i;
  std::string have;
  for (const auto& h : header) have += (have.empty() ? "" : ", ") + h;
  throw CsvError(source, header_line,
                 fmt::format("no column '{}' in the header (columns: {})", name, have));
}

std::optional<double> CsvTable::number_or_empty(size_t row, size_t col) const {
  const std::string& field = rows[row][col];
  if (field.empty()) return std::nullopt;
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw CsvError(source, lines[row],
                   fmt::format("column '{}': '{}' is not a number", header[col], field));
  }
  return value;
}

double CsvTable::number(size_t row, size_t col) const {
  if (auto v = number_or_empty(row, col)) return *v;
  throw CsvError(source, lines[row], fmt::format("column '{}' is empty", header[col]));
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
  CsvTable table;
  table.source = source;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> fields = split(t);
    if (table.header.empty()) {
      for (const auto& f : fields) {
        if (f.empty()) throw CsvError(source, line_no, "empty column name in the header");
      }
      table.header = std::move(fields);
      table.header_line = line_no;
      continue;
    }
    if (fields.size() != table.header.size()) {
      throw CsvError(
          source, line_no,
          fmt::format("{} field(s), but the header has {}", fields.size(), table.header.size()));
    }
    table.rows.push_back(std::move(fields));
    table.lines.push_back(line_no);
  }
  if (table.header.empty()) throw CsvError(source, 0, "empty file: no header row");
  return table;
}

CsvTable read_csv_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw CsvError(path, 0, "cannot read the file");
  std::ostringstream text;
  text << f.rdbuf();
  return parse_csv(text.str(), path);
}

}  // namespace hribench::bench
