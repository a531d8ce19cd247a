// A run directory read into the JSON the player draws from (replay.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hribench/controller/platform.h"
#include "hribench/core/csv.h"
#include "hribench/core/run_dir_reader.h"
#include "hribench/core/scenario_fit.h"
#include "hribench/core/trace.h"
#include "hribench/io/files.h"
#include "hribench/sim/kinematics.h"
#include "hribench/view/replay.h"

namespace hribench::view {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

/// The last component of a directory path, also when it ends in '/'.
std::string dir_name(const std::filesystem::path& dir) {
  const std::filesystem::path normal = dir.lexically_normal();
  const std::string name = normal.filename().string();
  return name.empty() ? normal.parent_path().filename().string() : name;
}

/// A trace column for the page: {"decimals": D, "deltas": [...]}, the values times 10^D as
/// integers (D the column's printed decimals, core::trace_columns), each as the change from
/// the value before (null stays null). A 600 s trace shrinks to about a third, which is most
/// of the page and of its load time. The player divides by 10^D, which gives the very double
/// the CSV text parses to (both are correctly rounded).
json encode_column(const std::vector<core::TraceRow>& rows, size_t col, int decimals) {
  json out = json::array();
  const double scale = std::pow(10.0, decimals);
  int64_t previous = 0;
  for (const core::TraceRow& row : rows) {
    const std::optional<double> v = core::trace_value(row, col);
    // a NaN (what a recorded run cannot know, bench/lab) is a missing value as well
    if (!v || std::isnan(*v)) {
      out.push_back(nullptr);
      continue;
    }
    const int64_t scaled = std::llround(*v * scale);
    out.push_back(scaled - previous);
    previous = scaled;
  }
  return json{{"decimals", decimals}, {"deltas", std::move(out)}};
}

std::string read_text(const std::filesystem::path& path) {
  std::optional<std::string> text = io::read_file(path);
  if (!text) throw ViewError(path.string(), 0, 0, "cannot be read (is this a run directory?)");
  return *text;
}

/// The rows of trace.csv (read and checked by core::read_run_dir) as one encoded column per
/// name. Sets the number of people and the first row-to-row period, s (0 with one row).
json encode_trace(const std::vector<core::TraceRow>& rows, const std::filesystem::path& path,
                  int* num_people, double* period_s) {
  if (rows.empty()) throw core::CsvError(path.string(), 0, 0, "the trace has no rows");
  *num_people = static_cast<int>(rows.front().people_m.size());
  if (*num_people == 0) {
    throw core::CsvError(path.string(), 1, 0, "no person in the trace (columns h1_x_m, h1_y_m)");
  }
  json trace = json::object();
  const std::vector<core::TraceColumn> columns = core::trace_columns(rows.front().people_m.size());
  for (size_t c = 0; c < columns.size(); ++c) {
    trace[columns[c].name] = encode_column(rows, c, columns[c].decimals);
  }
  *period_s =
      rows.size() > 1 ? core::printed_t_s(rows[1].t_us) - core::printed_t_s(rows[0].t_us) : 0.0;
  return trace;
}

/// events.csv's rows as [{t_s, actuator, command}].
json encode_events(const std::vector<core::EventRow>& rows) {
  json events = json::array();
  for (const core::EventRow& e : rows) {
    events.push_back({{"t_s", e.t_s}, {"actuator", e.actuator}, {"command", e.command}});
  }
  return events;
}

std::string summary_text(const json& summary, const char* key) {
  const auto it = summary.find(key);
  return it != summary.end() && it->is_string() ? it->get<std::string>() : "";
}

json geometry(const json& summary, double trace_period_s, int num_people,
              const core::Scenario* scenario, const std::filesystem::path& dir) {
  const sim::PlatformSpec platform = scenario ? scenario->platform : sim::PlatformSpec{};
  const sim::SonarSpec sonar = scenario ? scenario->sensors : sim::SonarSpec{};
  json g;
  g["from_scenario"] = scenario != nullptr;
  g["base_radius_m"] = platform.base_radius_m;
  g["wheel_radius_m"] = platform.wheel_radius_m;
  g["arm_length_m"] = platform.arm_length_m;
  g["ring_radius_m"] = sonar.ring_radius_m;
  g["cone_deg"] = sonar.cone_deg;
  g["max_range_m"] = sonar.max_range_m;
  json bearings = json::array();
  for (int16_t b : controller::kSensorBearingDeg) bearings.push_back(b);
  g["sensor_bearings_deg"] = bearings;
  json wheels = json::array();
  const auto& d = sim::wheel_directions();
  for (int i = 0; i < controller::kNumWheels; ++i) {
    wheels.push_back(std::atan2(d(1, i), d(0, i)) * 180.0 / kPi);
  }
  g["wheel_dirs_deg"] = wheels;

  // the run's own safe distance first: it is what the run was scored with
  const auto safe = summary.find("safe_distance_m");
  if (safe != summary.end() && safe->is_number()) {
    g["safe_distance_m"] = safe->get<double>();
  } else if (scenario) {
    g["safe_distance_m"] = scenario->metrics.safe_distance_m;
  } else {
    throw ViewError((dir / "summary.json").string(), 0, 0, "no safe_distance_m; give --scenario");
  }
  json radii = json::array();
  for (int k = 0; k < num_people; ++k) {
    radii.push_back(scenario ? scenario->humans[k].radius_m : sim::HumanSpec{}.radius_m);
  }
  g["people_radius_m"] = radii;
  json boxes = json::array();
  if (scenario) {
    for (const sim::Box& b : scenario->obstacles) {
      boxes.push_back({b.min.x(), b.min.y(), b.max.x(), b.max.y()});
    }
  }
  g["boxes"] = boxes;
  g["log_period_s"] = scenario ? scenario->log_period_s : trace_period_s;
  return g;
}

/// missed_pings.csv as [{t_s, sensor, person_m, reported_m (null: no echo)}]; an empty list
/// for a run directory written before hribench kept the file.
json load_missed_pings(const std::filesystem::path& path) {
  json pings = json::array();
  if (!std::filesystem::exists(path)) return pings;
  const core::CsvTable table = core::parse_csv(read_text(path), path.string());
  const size_t t_col = table.require("t_s"), sensor_col = table.require("sensor"),
               person_col = table.require("person_m"), reported_col = table.require("reported_m");
  for (size_t row = 0; row < table.rows.size(); ++row) {
    const double sensor = table.number(row, sensor_col);
    if (sensor != std::floor(sensor) || sensor < 1 || sensor > controller::kNumSensors) {
      throw core::CsvError(table.source, table.lines[row], table.columns[row][sensor_col],
                           fmt::format("sensor '{}' is not 1 to {}", table.rows[row][sensor_col],
                                       controller::kNumSensors));
    }
    const std::optional<double> reported = table.number_or_empty(row, reported_col);
    pings.push_back({{"t_s", table.number(row, t_col)},
                     {"sensor", static_cast<int>(sensor)},
                     {"person_m", table.number(row, person_col)},
                     {"reported_m", reported ? json(*reported) : json(nullptr)}});
  }
  return pings;
}

}  // namespace

json load_replay_run(const std::filesystem::path& dir, const core::Scenario* scenario) {
  core::RunDirFiles files = core::read_run_dir(dir);
  // the page has always held summary.json's keys sorted
  const json summary(files.summary);
  int num_people = 0;
  double period_s = 0.0;
  json trace = encode_trace(files.trace, dir / "trace.csv", &num_people, &period_s);
  json events = encode_events(files.events);
  json missed_pings = load_missed_pings(dir / "missed_pings.csv");
  const std::string name = summary_text(summary, "scenario");
  if (scenario) {
    core::check_scenario_fits_run(*scenario, {dir, name, static_cast<size_t>(num_people)});
  }
  json run;
  std::string label = name.empty() ? dir_name(dir) : name;
  const std::string algorithm = summary_text(summary, "algorithm");
  if (!algorithm.empty()) label += " · " + algorithm;
  const std::string runner = summary_text(summary, "runner");
  if (!runner.empty()) label += " (" + runner + ")";
  run["label"] = label;
  run["dir"] = dir_name(dir);
  run["geometry"] = geometry(summary, period_s, num_people, scenario, dir);
  run["summary"] = summary;
  run["events"] = std::move(events);
  run["missed_pings"] = std::move(missed_pings);
  run["trace"] = std::move(trace);
  return run;
}

}  // namespace hribench::view
