// results.csv: building rows from runs, and reading them back strictly.
#include "hribench/sweep/results.h"

#include <algorithm>
#include <charconv>
#include <string_view>

#include <fmt/format.h>

#include "hribench/core/run_dir.h"
#include "hribench/io/files.h"

namespace hribench::sweep {
namespace {

/// summary.json keys that are not metrics (they have their own columns or none).
constexpr std::string_view kNotMetrics[] = {"scenario", "algorithm", "seed", "version", "runner"};

bool is_metric(const std::string& key) {
  return std::find(std::begin(kNotMetrics), std::end(kNotMetrics), key) == std::end(kNotMetrics);
}

/// A JSON value as a cell: integers as integers, doubles in shortest round-trip form, null
/// as an empty cell.
std::string json_cell(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number_float()) return fmt::format("{}", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

/// Splits one CSV line (no newline) into cells, undoing csv_line's quoting; nullopt when
/// the quoting is broken.
std::optional<std::vector<std::string>> split_csv_line(std::string_view line) {
  std::vector<std::string> cells;
  std::string cell;
  size_t i = 0;
  while (true) {
    cell.clear();
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (true) {
        if (i >= line.size()) return std::nullopt;
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cell += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        cell += line[i++];
      }
      if (i < line.size() && line[i] != ',') return std::nullopt;
    } else {
      const size_t comma = line.find(',', i);
      const size_t end = comma == std::string_view::npos ? line.size() : comma;
      cell.assign(line.substr(i, end - i));
      if (cell.find('"') != std::string::npos) return std::nullopt;
      i = end;
    }
    cells.push_back(cell);
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return cells;
}

bool parse_size(const std::string& text, size_t* out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

const std::vector<std::string>& result_metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    const nlohmann::ordered_json summary = core::summary_json(core::RunOutput{});
    for (const auto& [key, value] : summary.items()) {
      if (is_metric(key)) out.push_back(key);
    }
    return out;
  }();
  return names;
}

std::vector<std::string> results_header(const Sweep& sweep) {
  std::vector<std::string> h = {"run_id", "point_id", "algorithm", "seed"};
  for (const auto& v : sweep.vary) h.push_back(v.path);
  for (const auto& m : result_metric_names()) h.push_back(m);
  return h;
}

ResultRow make_result_row(const Sweep& sweep, size_t run_id, const Replicate& replicate,
                          const core::RunOutput& run) {
  ResultRow row;
  row.run_id = run_id;
  row.cells.reserve(kResultsKeyColumns + sweep.vary.size() + result_metric_names().size());
  row.cells.push_back(fmt::format("{}", run_id));
  row.cells.push_back(fmt::format("{}", replicate.point_id));
  row.cells.push_back(controller::algorithm_name(sweep.algorithms[run_algorithm(sweep, run_id)]));
  row.cells.push_back(fmt::format("{}", replicate.seed));
  for (const auto& v : replicate.values) row.cells.push_back(v);
  const nlohmann::ordered_json summary = core::summary_json(run);
  for (const auto& [key, value] : summary.items()) {
    if (is_metric(key)) row.cells.push_back(json_cell(value));
  }
  return row;
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    const std::string& c = cells[i];
    if (c.find_first_of(",\"\n\r") == std::string::npos) {
      out += c;
      continue;
    }
    out += '"';
    for (char ch : c) {
      if (ch == '"') out += '"';
      out += ch;
    }
    out += '"';
  }
  out += '\n';
  return out;
}

std::string results_csv_text(const Sweep& sweep, std::vector<ResultRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const ResultRow& a, const ResultRow& b) { return a.run_id < b.run_id; });
  std::string text = csv_line(results_header(sweep));
  for (const auto& r : rows) text += csv_line(r.cells);
  return text;
}

ResultsFile read_results_file(const std::filesystem::path& path, const Sweep& sweep,
                              bool allow_torn_tail) {
  const std::string file = path.string();
  const std::optional<std::string> read = io::read_file(path);
  if (!read) throw ResultsError(file, 0, "cannot open the results file");
  const std::string& text = *read;

  const std::vector<std::string> header = results_header(sweep);
  ResultsFile out;
  std::vector<bool> seen(sweep.num_runs(), false);
  size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    ++line_no;
    const size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) {
      // a last line without its newline was cut short while being written
      if (!allow_torn_tail) throw ResultsError(file, line_no, "the last row is incomplete");
      out.torn_tail = true;
      break;
    }
    const std::string_view line(text.data() + pos, nl - pos);
    const auto cells = split_csv_line(line);
    if (line_no == 1) {
      if (!cells || *cells != header) {
        throw ResultsError(file, 1,
                           "the header is not that of this sweep (another sweep, or another "
                           "hribench version with other metrics?)");
      }
    } else {
      if (!cells || cells->size() != header.size()) {
        throw ResultsError(
            file, line_no,
            fmt::format("expected {} fields, found {}", header.size(), cells ? cells->size() : 0));
      }
      ResultRow row;
      if (!parse_size((*cells)[0], &row.run_id) || row.run_id >= sweep.num_runs()) {
        throw ResultsError(file, line_no,
                           fmt::format("run_id '{}' is not a run of this sweep (0..{})",
                                       (*cells)[0], sweep.num_runs() - 1));
      }
      const size_t rep = run_replicate(sweep, row.run_id);
      const std::string expect_point =
          fmt::format("{}", rep / static_cast<size_t>(sweep.runs_per_point));
      const std::string expect_alg =
          controller::algorithm_name(sweep.algorithms[run_algorithm(sweep, row.run_id)]);
      const std::string expect_seed = fmt::format("{}", replicate_seed(sweep.seed, rep));
      if ((*cells)[1] != expect_point || (*cells)[2] != expect_alg || (*cells)[3] != expect_seed) {
        throw ResultsError(file, line_no,
                           fmt::format("run {} should have point_id {}, algorithm {} and seed {}",
                                       row.run_id, expect_point, expect_alg, expect_seed));
      }
      if (seen[row.run_id]) {
        throw ResultsError(file, line_no, fmt::format("run {} appears twice", row.run_id));
      }
      seen[row.run_id] = true;
      row.cells = std::move(*cells);
      out.rows.push_back(std::move(row));
    }
    pos = nl + 1;
    out.good_bytes = pos;
  }
  if (line_no == 0 || out.good_bytes == 0) {
    if (!allow_torn_tail) throw ResultsError(file, 0, "the file is empty");
  }
  return out;
}

}  // namespace hribench::sweep
