#include "hribench/core/trace.h"

#include <charconv>
#include <cmath>
#include <iterator>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hribench/core/csv.h"

namespace hribench::core {
namespace {

// The columns before the people's, in file order.
constexpr const char* kFixedColumns[] = {
    "t_s",        "robot_x_m",   "robot_y_m",   "robot_heading_rad",
    "wheel1",     "wheel2",      "wheel3",      "servo1_deg",
    "servo2_deg", "arm_tip_x_m", "arm_tip_y_m", "arm_reacting",
    "s1_m",       "s2_m",        "s3_m",        "s4_m",
    "s5_m",       "s6_m",        "clearance_m", "arm_clearance_m"};
constexpr size_t kNumFixed = std::size(kFixedColumns);
// After the people's columns, so the output contract's prefix and the h columns stay put.
constexpr const char* kSsmColumn = "ssm_margin_m";
constexpr int kSsmDecimals = 4;

std::vector<std::string> column_names(size_t num_humans, bool with_ssm = true) {
  std::vector<std::string> names(std::begin(kFixedColumns), std::end(kFixedColumns));
  for (size_t k = 1; k <= num_humans; ++k) {
    names.push_back(fmt::format("h{}_x_m", k));
    names.push_back(fmt::format("h{}_y_m", k));
  }
  if (with_ssm) names.push_back(kSsmColumn);
  return names;
}

// `v` printed with `decimals` decimals and read back: the value a reader of trace.csv sees.
double printed(double v, int decimals) {
  char buf[64];
  const auto end = fmt::format_to_n(buf, sizeof buf, "{:.{}f}", v, decimals).out;
  double out = 0.0;
  std::from_chars(buf, end, out);
  return out;
}

// Decimals of each fixed column, in kFixedColumns order: 0.01 s, 0.1 mm, 1e-5 rad, drives in
// hundredths, 0.1 deg, 0.1 mm, 0/1, 1 mm readings, 0.1 mm clearances.
constexpr int kFixedDecimals[] = {2, 4, 4, 5, 2, 2, 2, 1, 1, 4, 4, 0, 3, 3, 3, 3, 3, 3, 4, 4};
static_assert(std::size(kFixedDecimals) == kNumFixed);
constexpr int kPersonDecimals = 4;

}  // namespace

std::vector<TraceColumn> trace_columns(size_t num_humans) {
  std::vector<TraceColumn> columns;
  const std::vector<std::string> names = column_names(num_humans);
  for (size_t c = 0; c < names.size(); ++c) {
    const bool ssm = c + 1 == names.size();
    columns.push_back({names[c], c < kNumFixed ? kFixedDecimals[c]
                                 : ssm         ? kSsmDecimals
                                               : kPersonDecimals});
  }
  return columns;
}

std::optional<double> trace_value(const TraceRow& r, size_t col) {
  switch (col) {
    case 0:
      return static_cast<double>(r.t_us) * 1e-6;
    case 1:
      return r.position_m.x();
    case 2:
      return r.position_m.y();
    case 3:
      return r.heading_rad;
    case 4:
    case 5:
    case 6:
      return r.drive[col - 4] / 100.0;
    case 7:
      return r.servo1_deg;
    case 8:
      return r.servo2_deg;
    case 9:
      return r.arm_tip_m.x();
    case 10:
      return r.arm_tip_m.y();
    case 11:
      return r.arm_reacting ? 1.0 : 0.0;
    case 18:
      return r.clearance_m;
    case 19:
      return r.arm_clearance_m;
    default:
      break;
  }
  if (col < kNumFixed) return r.reading_m[col - 12];  // s1_m .. s6_m
  if (col == kNumFixed + 2 * r.people_m.size()) return r.ssm_margin_m;
  const sim::Vec2& h = r.people_m[(col - kNumFixed) / 2];
  return (col - kNumFixed) % 2 == 0 ? h.x() : h.y();
}

TraceRow make_trace_row(const sim::WorldModel& model, const sim::WorldState& state,
                        const std::array<std::optional<double>, controller::kNumSensors>& readings,
                        double clearance_m, double arm_clearance_m) {
  TraceRow row;
  row.t_us = state.t_us;
  row.position_m = state.position;
  row.heading_rad = state.heading_rad;
  for (int i = 0; i < controller::kNumWheels; ++i) row.drive[i] = state.drive[i];
  row.servo1_deg = state.servo1_deg;
  row.servo2_deg = state.servo2_deg;
  row.arm_tip_m = sim::arm_tip(model, state);
  row.arm_reacting = state.servo1_cmd_deg != controller::kServoUprightDeg ||
                     state.servo2_cmd_deg != controller::kServoUprightDeg;
  row.reading_m = readings;
  row.clearance_m = clearance_m;
  row.arm_clearance_m = arm_clearance_m;
  row.people_m = state.humans;
  return row;
}

std::string trace_csv(const std::vector<TraceRow>& rows, size_t num_humans) {
  std::string text;
  for (const std::string& name : column_names(num_humans)) {
    text += (text.empty() ? "" : ",") + name;
  }
  // the one text column, last: the faults in force ("" for none)
  text += ",faults\n";
  auto out = std::back_inserter(text);
  const std::vector<TraceColumn> columns = trace_columns(num_humans);
  for (const TraceRow& r : rows) {
    for (size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) text += ',';
      // an empty field is a reading without echo, or a value the run cannot know (NaN: a
      // clearance or a person of a recorded run without a track)
      if (const std::optional<double> v = trace_value(r, c); v && !std::isnan(*v)) {
        fmt::format_to(out, "{:.{}f}", *v, columns[c].decimals);
      }
    }
    text += ',';
    text += r.faults;
    text += '\n';
  }
  return text;
}

double printed_t_s(int64_t t_us) {
  return printed(static_cast<double>(t_us) * 1e-6, 2);
}

TraceRow as_printed(const TraceRow& row) {
  TraceRow p = row;
  p.t_us = std::llround(printed_t_s(row.t_us) * 1e6);
  p.position_m = {printed(row.position_m.x(), 4), printed(row.position_m.y(), 4)};
  p.heading_rad = printed(row.heading_rad, 5);
  p.servo1_deg = printed(row.servo1_deg, 1);
  p.servo2_deg = printed(row.servo2_deg, 1);
  p.arm_tip_m = {printed(row.arm_tip_m.x(), 4), printed(row.arm_tip_m.y(), 4)};
  for (auto& r : p.reading_m) {
    if (r) r = printed(*r, 3);
  }
  p.clearance_m = printed(row.clearance_m, 4);
  p.arm_clearance_m = printed(row.arm_clearance_m, 4);
  if (row.ssm_margin_m) p.ssm_margin_m = printed(*row.ssm_margin_m, kSsmDecimals);
  for (sim::Vec2& h : p.people_m) h = {printed(h.x(), 4), printed(h.y(), 4)};
  return p;
}

std::vector<TraceRow> read_trace_csv(const std::filesystem::path& path) {
  const CsvTable t = read_csv_file(path.string());

  // the header: the fixed columns in order, pairs of person columns, ssm_margin_m, then the
  // text column faults (a trace written before either existed lacks it)
  // (and, in a recording, the controller's phase after faults: bench/lab writes it, docs/
  // lab.md; the figures and the replay page do not use it, so it is read past)
  const bool has_phase = t.header.size() >= 2 && t.header.back() == "phase" &&
                         t.header[t.header.size() - 2] == "faults";
  const bool faults_last = !t.header.empty() && t.header.back() == "faults";
  const size_t text_columns = has_phase ? 2 : (faults_last ? 1 : 0);
  const bool has_faults = text_columns > 0;
  const size_t numeric = t.header.size() - text_columns;
  const bool with_ssm = numeric > 0 && t.header[numeric - 1] == kSsmColumn;
  const size_t rest = numeric - (with_ssm ? 1 : 0);
  const size_t people = rest > kNumFixed ? (rest - kNumFixed + 1) / 2 : 0;
  std::vector<std::string> expected = column_names(people, with_ssm);
  if (has_faults) expected.push_back("faults");
  if (has_phase) expected.push_back("phase");
  for (size_t i = 0; i < std::max(expected.size(), t.header.size()); ++i) {
    if (i < expected.size() && i < t.header.size() && t.header[i] == expected[i]) continue;
    // a short header is pointed at just past its last name
    const int col = i < t.header.size()
                        ? t.header_columns[i]
                        : t.header_columns.back() + static_cast<int>(t.header.back().size());
    const std::string what = i < expected.size()
                                 ? fmt::format("expected column '{}' here", expected[i])
                                 : fmt::format("unexpected column '{}'", t.header[i]);
    throw CsvError(t.source, t.header_line, col,
                   fmt::format("{} (trace.csv columns: {}, then h1_x_m, h1_y_m, ... for each "
                               "person, then ssm_margin_m, then faults)",
                               what, fmt::join(kFixedColumns, ", ")));
  }

  std::vector<TraceRow> rows;
  rows.reserve(t.rows.size());
  for (size_t r = 0; r < t.rows.size(); ++r) {
    auto num = [&](size_t c) { return t.number(r, c); };
    TraceRow row;
    row.t_us = std::llround(num(0) * 1e6);
    row.position_m = {num(1), num(2)};
    row.heading_rad = num(3);
    for (int i = 0; i < controller::kNumWheels; ++i) {
      const double wheel = num(4 + i);
      if (std::abs(wheel) > 1.0) {
        throw CsvError(
            t.source, t.lines[r], t.columns[r][4 + i],
            fmt::format("column 'wheel{}': {} is outside -1..1", i + 1, t.rows[r][4 + i]));
      }
      row.drive[i] = static_cast<int8_t>(std::llround(wheel * controller::kFullDrive));
    }
    row.servo1_deg = num(7);
    row.servo2_deg = num(8);
    row.arm_tip_m = {num(9), num(10)};
    const double reacting = num(11);
    if (reacting != 0.0 && reacting != 1.0) {
      throw CsvError(t.source, t.lines[r], t.columns[r][11],
                     fmt::format("column 'arm_reacting': '{}' is not 0 or 1", t.rows[r][11]));
    }
    row.arm_reacting = reacting == 1.0;
    for (int k = 0; k < controller::kNumSensors; ++k)
      row.reading_m[k] = t.number_or_empty(r, 12 + k);
    // an empty clearance or person field is a value the run could not know (NaN)
    auto known = [&](size_t c) { return t.number_or_empty(r, c).value_or(std::nan("")); };
    row.clearance_m = known(18);
    row.arm_clearance_m = known(19);
    for (size_t k = 0; k < people; ++k) {
      row.people_m.emplace_back(known(kNumFixed + 2 * k), known(kNumFixed + 2 * k + 1));
    }
    if (with_ssm) row.ssm_margin_m = t.number_or_empty(r, kNumFixed + 2 * people);
    if (has_faults) row.faults = t.rows[r][numeric];
    // after the whole row is read, so a malformed field is named before the order
    if (r > 0 && !(row.t_us > rows.back().t_us)) {
      throw CsvError(t.source, t.lines[r], t.columns[r][0],
                     fmt::format("t_s {} does not come after the row before ({})", t.rows[r][0],
                                 t.rows[r - 1][0]));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

void check_trace_reaches_end(const std::vector<TraceRow>& rows, const std::string& source,
                             double duration_s) {
  if (rows.empty() || !std::isfinite(duration_s)) return;
  const double last_s = printed_t_s(rows.back().t_us);
  const double period_s =
      rows.size() > 1 ? printed_t_s(rows[1].t_us) - printed_t_s(rows[0].t_us) : 0.0;
  // half the 0.01 s of a printed time, and a little for the subtraction
  const double slack_s = period_s + 0.005 + 1e-9;
  if (duration_s - last_s <= slack_s) return;
  // the header is line 1, so the last row is line rows.size() + 1
  throw CsvError(source, static_cast<int>(rows.size()) + 1, 1,
                 fmt::format("the trace ends at t_s {:.2f}, but the run lasted {:g} s "
                             "(summary.json duration_s): the file is cut short; run the "
                             "scenario again for a whole trace",
                             last_s, duration_s));
}

}  // namespace hribench::core
