#include "hribench/core/run_dir_reader.h"

#include <algorithm>
#include <optional>
#include <regex>

#include <fmt/format.h>

#include "hribench/core/csv.h"
#include "hribench/io/files.h"

namespace hribench::core {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::optional<std::string> text = io::read_file(path);
  if (!text) throw RunDirError(path.string(), 0, 0, "cannot be read (is this a run directory?)");
  return *text;
}

}  // namespace

nlohmann::ordered_json read_summary_json(const std::filesystem::path& path) {
  const std::string text = read_text(path);
  nlohmann::ordered_json summary;
  try {
    summary = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character
    const size_t at = e.byte == 0 ? 0 : std::min(e.byte - 1, text.size());
    int line = 1, column = 1;
    for (size_t i = 0; i < at; ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    // nlohmann's message is "[json.exception...] parse error at line L, column C: WHY"
    std::string why = e.what();
    std::smatch m;
    if (std::regex_search(why, m, std::regex(R"(column \d+: (.*)$)"))) why = m[1];
    throw RunDirError(path.string(), line, column, fmt::format("not JSON: {}", why));
  }
  if (!summary.is_object()) throw RunDirError(path.string(), 0, 0, "not a JSON object");
  return summary;
}

std::vector<EventRow> read_events_csv(const std::filesystem::path& path) {
  const CsvTable table = parse_csv(read_text(path), path.string());
  const size_t t_col = table.require("t_s"), actuator_col = table.require("actuator"),
               command_col = table.require("command");
  std::vector<EventRow> events;
  for (size_t row = 0; row < table.rows.size(); ++row) {
    const std::string& actuator = table.rows[row][actuator_col];
    if (actuator != "arm" && actuator != "base") {
      throw CsvError(table.source, table.lines[row], table.columns[row][actuator_col],
                     fmt::format("actuator '{}' is neither arm nor base", actuator));
    }
    events.push_back(
        {table.number(row, t_col), actuator, table.rows[row][command_col], table.rows[row][t_col]});
  }
  return events;
}

RunDirFiles read_run_dir(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw RunDirError(
        dir.string(), 0, 0,
        std::filesystem::exists(dir) ? "not a run directory" : "no such run directory");
  }
  RunDirFiles files;
  files.summary = read_summary_json(dir / "summary.json");
  const std::filesystem::path trace_path = dir / "trace.csv";
  // an untraced run writes no trace.csv; say so rather than only that a file is missing
  if (!std::filesystem::exists(trace_path)) {
    throw RunDirError(trace_path.string(), 0, 0,
                      "cannot be read (is this a run directory of a traced run?)");
  }
  files.trace = read_trace_csv(trace_path);
  const auto duration = files.summary.find("duration_s");
  if (duration != files.summary.end() && duration->is_number()) {
    check_trace_reaches_end(files.trace, trace_path.string(), duration->get<double>());
  }
  files.events = read_events_csv(dir / "events.csv");
  return files;
}

}  // namespace hribench::core
