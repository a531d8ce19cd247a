// results.csv: typed rows, the one table of metric columns, and reading files back strictly.
#include "hribench/sweep/results.h"

#include <algorithm>
#include <charconv>
#include <variant>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hribench/io/files.h"

namespace hribench::sweep {
namespace {

/// Number of leading columns before the varied paths: run_id, point_id, algorithm, seed.
constexpr size_t kKeyColumns = 4;

/// Where a metric column's value lives: a Summary field (a real, a count, an optional real
/// or one real per person) or the row's safe distance.
using MetricField = std::variant<double core::Summary::*, int core::Summary::*,
                                 std::optional<double> core::Summary::*,
                                 std::vector<double> core::Summary::*, double ResultRow::*>;

/// One metric column of results.csv.
struct MetricColumn {
  const char* name;
  MetricField field;
};

/// Every metric column, in the order of core::summary_json (sweep_results_test holds the
/// two equal). The one list of metrics: it names the columns, writes, reads and gives
/// the values the report uses.
const MetricColumn kMetricColumns[] = {
    {"duration_s", &core::Summary::duration_s},
    {"min_clearance_m", &core::Summary::min_clearance_m},
    {"min_arm_clearance_m", &core::Summary::min_arm_clearance_m},
    {"contacts", &core::Summary::contacts},
    {"contact_time_s", &core::Summary::contact_time_s},
    {"first_contact_s", &core::Summary::first_contact_s},
    {"time_unsafe_s", &core::Summary::time_unsafe_s},
    {"reaction_latency_s", &core::Summary::reaction_latency_s},
    {"max_reaction_latency_s", &core::Summary::max_reaction_latency_s},
    {"unanswered_intrusions", &core::Summary::unanswered_intrusions},
    {"arm_reactions", &core::Summary::arm_reactions},
    {"base_moves", &core::Summary::base_moves},
    {"base_travel_m", &core::Summary::base_travel_m},
    {"pings", &core::Summary::pings},
    {"missed_pings", &core::Summary::missed_pings},
    {"obstacle_contacts", &core::Summary::obstacle_contacts},
    {"safe_distance_m", &ResultRow::safe_distance_m},
    {"intrusions", &core::Summary::intrusions},
    {"time_unsafe_at_rest_s", &core::Summary::time_unsafe_at_rest_s},
    {"loops", &core::Summary::loops},
    {"mean_loop_s", &core::Summary::mean_loop_s},
    {"robot_on_person_contacts", &core::Summary::robot_on_person_contacts},
    {"person_on_robot_contacts", &core::Summary::person_on_robot_contacts},
    {"intimate_space_time_pct", &core::Summary::intimate_space_time_pct},
    {"personal_space_time_pct", &core::Summary::personal_space_time_pct},
    {"social_space_time_pct", &core::Summary::social_space_time_pct},
    {"danger_frequency", &core::Summary::danger_frequency},
    {"min_time_to_collision_s", &core::Summary::min_time_to_collision_s},
    {"path_length_m", &core::Summary::path_length_m},
    {"time_not_moving_s", &core::Summary::time_not_moving_s},
    {"avg_speed_mps", &core::Summary::avg_speed_mps},
    {"min_ssm_margin_m", &core::Summary::min_ssm_margin_m},
    {"ssm_violation_time_s", &core::Summary::ssm_violation_time_s},
    {"ssm_reaction_time_s", &core::Summary::ssm_reaction_time_s},
};
constexpr size_t kNumMetrics = std::size(kMetricColumns);

/// A real as summary.json's numbers are written into results.csv: shortest round-trip.
std::string real_cell(double v) {
  return fmt::format("{}", v);
}

/// Separates the per-person values of one cell ("0.25;0.3"): no comma, so the cell needs no
/// quoting, and a one-person scenario's cell is a plain number.
constexpr char kPersonSeparator = ';';

/// The cell of metric column `c` of `row`: integers as integers, reals in shortest
/// round-trip form, a null as an empty cell, per-person reals separated by ';'.
std::string metric_cell(const ResultRow& row, const MetricColumn& c) {
  if (const auto* list = std::get_if<std::vector<double> core::Summary::*>(&c.field)) {
    std::string cell;
    for (double v : row.summary.*(*list)) {
      if (!cell.empty()) cell += kPersonSeparator;
      cell += real_cell(v);
    }
    return cell;
  }
  if (const auto* real = std::get_if<double core::Summary::*>(&c.field))
    return real_cell(row.summary.*(*real));
  if (const auto* count = std::get_if<int core::Summary::*>(&c.field))
    return fmt::format("{}", row.summary.*(*count));
  if (const auto* opt = std::get_if<std::optional<double> core::Summary::*>(&c.field)) {
    const std::optional<double>& v = row.summary.*(*opt);
    return v ? real_cell(*v) : std::string();
  }
  return real_cell(row.*std::get<double ResultRow::*>(c.field));
}

template <typename T>
bool parse_number(std::string_view text, T* out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return !text.empty() && ec == std::errc() && end == text.data() + text.size();
}

/// Reads `cell` into metric column `c` of `row`; false when it is not a value of the
/// column's kind.
bool read_metric_cell(const std::string& cell, const MetricColumn& c, ResultRow* row) {
  if (const auto* list = std::get_if<std::vector<double> core::Summary::*>(&c.field)) {
    std::vector<double>& v = row->summary.*(*list);
    v.clear();
    const std::string_view text(cell);
    size_t at = 0;
    while (at < text.size()) {
      const size_t end = std::min(text.find(kPersonSeparator, at), text.size());
      if (!parse_number(text.substr(at, end - at), &v.emplace_back())) return false;
      at = end + 1;
      if (end + 1 == text.size()) return false;  // a trailing separator
    }
    return true;
  }
  if (const auto* real = std::get_if<double core::Summary::*>(&c.field))
    return parse_number(cell, &(row->summary.*(*real)));
  if (const auto* count = std::get_if<int core::Summary::*>(&c.field))
    return parse_number(cell, &(row->summary.*(*count)));
  if (const auto* opt = std::get_if<std::optional<double> core::Summary::*>(&c.field)) {
    std::optional<double>& v = row->summary.*(*opt);
    if (cell.empty()) {
      v.reset();
      return true;
    }
    double x = 0.0;
    if (!parse_number(cell, &x)) return false;
    v = x;
    return true;
  }
  return parse_number(cell, &(row->*std::get<double ResultRow::*>(c.field)));
}

/// What a cell of column `c` holds, for messages.
const char* metric_kind(const MetricColumn& c) {
  if (std::holds_alternative<int core::Summary::*>(c.field)) return "an integer";
  if (std::holds_alternative<std::optional<double> core::Summary::*>(c.field))
    return "a number or nothing";
  if (std::holds_alternative<std::vector<double> core::Summary::*>(c.field))
    return "numbers separated by ';', one per person";
  return "a number";
}

constexpr size_t kNotVaried = static_cast<size_t>(-1);

/// For each metric, the vary entry whose path is the metric's name (varying duration_s
/// makes duration_s both), else kNotVaried. Such a metric has no column of its own: its
/// value is the varied one, so that every column name is unique.
std::vector<size_t> varied_metrics(const Sweep& sweep) {
  std::vector<size_t> out(kNumMetrics, kNotVaried);
  for (size_t m = 0; m < kNumMetrics; ++m) {
    for (size_t v = 0; v < sweep.vary.size(); ++v) {
      if (sweep.vary[v].path == kMetricColumns[m].name) out[m] = v;
    }
  }
  return out;
}

std::vector<std::string> results_header(const Sweep& sweep) {
  std::vector<std::string> h = {"run_id", "point_id", "algorithm", "seed"};
  for (const auto& v : sweep.vary) h.push_back(v.path);
  const std::vector<size_t> varied = varied_metrics(sweep);
  for (size_t m = 0; m < kNumMetrics; ++m) {
    if (varied[m] == kNotVaried) h.push_back(kMetricColumns[m].name);
  }
  return h;
}

/// One CSV line (with its newline): cells holding a comma, a quote or a newline are quoted.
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

/// Why a results file's header `got` is not `want`: the sweep's key and varied columns
/// differ (another sweep), or only the metric columns do (another hribench version, e.g. one
/// from before the social-navigation and separation metrics), naming the columns.
std::string header_mismatch(const std::optional<std::vector<std::string>>& got,
                            const std::vector<std::string>& want) {
  const size_t first_metric = want.size() - kNumMetrics;
  if (!got || got->size() < first_metric ||
      !std::equal(want.begin(), want.begin() + first_metric, got->begin())) {
    return "the header is not that of this sweep (another sweep, or another hribench version "
           "with other metrics?)";
  }
  std::vector<std::string> missing, unknown;
  const std::vector<std::string> got_metrics(got->begin() + first_metric, got->end());
  for (size_t i = first_metric; i < want.size(); ++i) {
    if (std::find(got_metrics.begin(), got_metrics.end(), want[i]) == got_metrics.end())
      missing.push_back(want[i]);
  }
  for (const auto& g : got_metrics) {
    if (std::find(want.begin() + first_metric, want.end(), g) == want.end()) unknown.push_back(g);
  }
  if (unknown.size() == got_metrics.size()) {
    return "the header is not that of this sweep (another sweep, or another hribench version "
           "with other metrics?)";
  }
  std::string why = "the metric columns are those of another hribench version";
  if (!missing.empty()) why += fmt::format("; the file lacks {}", fmt::join(missing, ", "));
  if (!unknown.empty())
    why += fmt::format("; this version does not write {}", fmt::join(unknown, ", "));
  if (missing.empty() && unknown.empty()) why += "; they are in another order";
  return why +
         ". Rerun the sweep into a new directory with this version (its rows cannot be "
         "resumed or merged)";
}

}  // namespace

const std::vector<std::string>& result_metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const MetricColumn& c : kMetricColumns) out.push_back(c.name);
    return out;
  }();
  return names;
}

std::optional<double> result_metric_value(const ResultRow& row, size_t metric) {
  const MetricField& f = kMetricColumns[metric].field;
  if (const auto* real = std::get_if<double core::Summary::*>(&f)) return row.summary.*(*real);
  if (const auto* count = std::get_if<int core::Summary::*>(&f))
    return static_cast<double>(row.summary.*(*count));
  if (const auto* opt = std::get_if<std::optional<double> core::Summary::*>(&f))
    return row.summary.*(*opt);
  if (const auto* list = std::get_if<std::vector<double> core::Summary::*>(&f)) {
    // the statistics take the mean over the people
    const std::vector<double>& v = row.summary.*(*list);
    if (v.empty()) return std::nullopt;
    double sum = 0.0;
    for (double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  }
  return row.*std::get<double ResultRow::*>(f);
}

ResultRow make_result_row(const Sweep& sweep, size_t run_id, const Replicate& replicate,
                          const core::RunOutput& run) {
  ResultRow row;
  row.run_id = run_id;
  row.point_id = replicate.point_id;
  row.algorithm = sweep.study.algorithms[run_algorithm(sweep, run_id)];
  row.seed = replicate.seed;
  row.varied = replicate.values;
  row.summary = run.summary;
  row.safe_distance_m = run.safe_distance_m;
  // a metric that is also varied holds the varied value (the run's duration_s is that
  // value rounded to the simulation's microsecond), as the row read back from the file will
  const std::vector<size_t> varied = varied_metrics(sweep);
  for (size_t m = 0; m < kNumMetrics; ++m) {
    if (varied[m] != kNotVaried) read_metric_cell(row.varied[varied[m]], kMetricColumns[m], &row);
  }
  return row;
}

std::string result_csv_line(const Sweep& sweep, const ResultRow& row) {
  const std::vector<size_t> varied = varied_metrics(sweep);
  std::vector<std::string> cells;
  cells.reserve(kKeyColumns + row.varied.size() + kNumMetrics);
  cells.push_back(fmt::format("{}", row.run_id));
  cells.push_back(fmt::format("{}", row.point_id));
  cells.push_back(controller::algorithm_name(row.algorithm));
  cells.push_back(fmt::format("{}", row.seed));
  for (const auto& v : row.varied) cells.push_back(v);
  for (size_t m = 0; m < kNumMetrics; ++m) {
    if (varied[m] == kNotVaried) cells.push_back(metric_cell(row, kMetricColumns[m]));
  }
  return csv_line(cells);
}

ParsedResultLine parse_result_line(std::string_view line, const Sweep& sweep) {
  ParsedResultLine out;
  const std::vector<size_t> varied = varied_metrics(sweep);
  const size_t columns =
      kKeyColumns + sweep.vary.size() + kNumMetrics -
      static_cast<size_t>(
          std::count_if(varied.begin(), varied.end(), [](size_t v) { return v != kNotVaried; }));
  const auto cells = split_csv_line(line);
  if (!cells || cells->size() != columns) {
    out.error = fmt::format("expected {} fields, found {}", columns, cells ? cells->size() : 0);
    return out;
  }
  // the key: a run of this sweep, with the point, algorithm and seed the layout gives it
  ResultRow row;
  if (!parse_number(std::string_view((*cells)[0]), &row.run_id) || row.run_id >= sweep.num_runs()) {
    out.error = fmt::format("run_id '{}' is not a run of this sweep (0..{})", (*cells)[0],
                            sweep.num_runs() - 1);
    return out;
  }
  const size_t rep = run_replicate(sweep, row.run_id);
  row.point_id = rep / static_cast<size_t>(sweep.runs_per_point);
  row.algorithm = sweep.study.algorithms[run_algorithm(sweep, row.run_id)];
  row.seed = replicate_seed(sweep.study.seed, rep);
  const std::string expect_point = fmt::format("{}", row.point_id);
  const std::string expect_alg = controller::algorithm_name(row.algorithm);
  const std::string expect_seed = fmt::format("{}", row.seed);
  if ((*cells)[1] != expect_point || (*cells)[2] != expect_alg || (*cells)[3] != expect_seed) {
    out.error = fmt::format("run {} should have point_id {}, algorithm {} and seed {}", row.run_id,
                            expect_point, expect_alg, expect_seed);
    return out;
  }
  const size_t first_metric = kKeyColumns + sweep.vary.size();
  row.varied.assign(cells->begin() + kKeyColumns, cells->begin() + first_metric);
  // the metrics: each must read back to the very cell, or a resumed file would change; a
  // varied one is in its varied column
  size_t next = first_metric;
  for (size_t m = 0; m < kNumMetrics; ++m) {
    const MetricColumn& c = kMetricColumns[m];
    if (varied[m] != kNotVaried) {
      const std::string& cell = row.varied[varied[m]];
      if (!read_metric_cell(cell, c, &row)) {
        out.error = fmt::format("column {} (varied, and a metric) holds '{}', not {}", c.name, cell,
                                metric_kind(c));
        return out;
      }
      continue;
    }
    const std::string& cell = (*cells)[next++];
    if (!read_metric_cell(cell, c, &row) || metric_cell(row, c) != cell) {
      out.error = fmt::format("column {} holds '{}', not {} as hribench writes it", c.name, cell,
                              metric_kind(c));
      return out;
    }
  }
  if (result_csv_line(sweep, row) != std::string(line) + '\n') {
    out.error = "the row is not quoted as hribench writes it";
    return out;
  }
  out.row = std::move(row);
  return out;
}

std::string results_csv_text(const Sweep& sweep, std::vector<ResultRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const ResultRow& a, const ResultRow& b) { return a.run_id < b.run_id; });
  std::string text = csv_line(results_header(sweep));
  for (const auto& r : rows) text += result_csv_line(sweep, r);
  return text;
}

ResultsFile read_results_file(const std::filesystem::path& path, const Sweep& sweep,
                              bool allow_torn_tail) {
  const std::string file = path.string();
  const std::optional<std::string> read = io::read_file(path);
  if (!read) throw ResultsError(file, 0, "cannot open the results file");
  return parse_results_text(*read, file, sweep, allow_torn_tail);
}

ResultsFile parse_results_text(std::string_view text, const std::string& file, const Sweep& sweep,
                               bool allow_torn_tail) {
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
    if (!line.empty() && line.back() == '\r') {
      throw ResultsError(file, line_no,
                         "the line ends in CRLF, as another program saves a file: hribench "
                         "writes results.csv with LF line ends and reads it back only so");
    }
    if (line_no == 1) {
      const auto cells = split_csv_line(line);
      if (!cells || *cells != header) throw ResultsError(file, 1, header_mismatch(cells, header));
    } else {
      ParsedResultLine parsed = parse_result_line(line, sweep);
      if (!parsed.row) throw ResultsError(file, line_no, parsed.error);
      ResultRow& row = *parsed.row;
      if (seen[row.run_id]) {
        throw ResultsError(file, line_no, fmt::format("run {} appears twice", row.run_id));
      }
      seen[row.run_id] = true;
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
