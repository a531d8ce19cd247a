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

std::vector<std::string> column_names(size_t num_humans) {
  std::vector<std::string> names(std::begin(kFixedColumns), std::end(kFixedColumns));
  for (size_t k = 1; k <= num_humans; ++k) {
    names.push_back(fmt::format("h{}_x_m", k));
    names.push_back(fmt::format("h{}_y_m", k));
  }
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

}  // namespace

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
  text += '\n';
  auto out = std::back_inserter(text);
  for (const TraceRow& r : rows) {
    fmt::format_to(
        out, "{:.2f},{:.4f},{:.4f},{:.5f},{:.2f},{:.2f},{:.2f},{:.1f},{:.1f},{:.4f},{:.4f},{:d}",
        static_cast<double>(r.t_us) * 1e-6, r.position_m.x(), r.position_m.y(), r.heading_rad,
        r.drive[0] / 100.0, r.drive[1] / 100.0, r.drive[2] / 100.0, r.servo1_deg, r.servo2_deg,
        r.arm_tip_m.x(), r.arm_tip_m.y(), r.arm_reacting ? 1 : 0);
    for (const auto& reading : r.reading_m) {
      if (reading) {
        fmt::format_to(out, ",{:.3f}", *reading);
      } else {
        text += ',';
      }
    }
    fmt::format_to(out, ",{:.4f},{:.4f}", r.clearance_m, r.arm_clearance_m);
    for (const sim::Vec2& h : r.people_m) fmt::format_to(out, ",{:.4f},{:.4f}", h.x(), h.y());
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
  for (sim::Vec2& h : p.people_m) h = {printed(h.x(), 4), printed(h.y(), 4)};
  return p;
}

std::vector<TraceRow> read_trace_csv(const std::filesystem::path& path) {
  const CsvTable t = read_csv_file(path.string());

  // the header: the fixed columns in order, then pairs of person columns
  const size_t people = t.header.size() > kNumFixed ? (t.header.size() - kNumFixed + 1) / 2 : 0;
  const std::vector<std::string> expected = column_names(people);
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
                               "person)",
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
    row.clearance_m = num(18);
    row.arm_clearance_m = num(19);
    for (size_t k = 0; k < people; ++k) {
      row.people_m.emplace_back(num(kNumFixed + 2 * k), num(kNumFixed + 2 * k + 1));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace hribench::core
