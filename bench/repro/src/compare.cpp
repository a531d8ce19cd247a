#include "hribench/repro/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "compare_panels.h"
#include "hribench/core/trace.h"
#include "hribench/io/files.h"

namespace hribench::repro {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string summary_string(const nlohmann::ordered_json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

// A number of summary.json, NaN when null or absent.
double summary_number(const nlohmann::ordered_json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : kNaN;
}

bool upright(const std::string& arm_command) {
  return arm_command == "90/90";
}

// Known clearance values of a run: an unknown one (a recorded run without a track) is NaN.
bool any_known(const std::vector<core::TraceRow>& trace) {
  return std::any_of(trace.begin(), trace.end(),
                     [](const core::TraceRow& r) { return !std::isnan(r.clearance_m); });
}

// Starts of the episodes where clearance < limit (intrusions) or <= limit (contacts), from
// the trace's rows; unknown rows neither start nor end one.
std::vector<EventTime> episodes(const std::vector<core::TraceRow>& trace, double limit,
                                bool inclusive) {
  std::vector<EventTime> out;
  bool inside = false;
  for (const core::TraceRow& r : trace) {
    if (std::isnan(r.clearance_m)) continue;
    const bool now = inclusive ? r.clearance_m <= limit : r.clearance_m < limit;
    if (now && !inside) {
      const double t = core::printed_t_s(r.t_us);
      out.push_back({EventTime::State::kAt, t, fmt::format("{:.2f}", t), ""});
    }
    inside = now;
  }
  return out;
}

// Every event of one run by kind, in time order.
std::vector<std::pair<std::string, std::vector<EventTime>>> run_events(const CompareRun& run) {
  std::vector<std::pair<std::string, std::vector<EventTime>>> kinds = {
      {"intrusion", {}}, {"arm tilt", {}},  {"arm upright", {}},
      {"base move", {}}, {"base stop", {}}, {"contact", {}}};
  auto at = [](const core::EventRow& e, const std::string& detail) {
    return EventTime{EventTime::State::kAt, e.t_s, e.t_text, detail};
  };
  for (const core::EventRow& e : run.events) {
    if (e.actuator == "arm") {
      if (upright(e.command)) {
        kinds[2].second.push_back(at(e, ""));
      } else {
        kinds[1].second.push_back(at(e, e.command));
      }
    } else if (e.command == "stop") {
      kinds[4].second.push_back(at(e, ""));
    } else {
      kinds[3].second.push_back(at(e, e.command));
    }
  }
  if (run.knows_clearance && !std::isnan(run.figure.safe_distance_m)) {
    kinds[0].second = episodes(run.figure.trace, run.figure.safe_distance_m, false);
    kinds[5].second = episodes(run.figure.trace, 0.0, true);
  }
  return kinds;
}

std::string md_number(const std::optional<double>& v, bool integer, bool sign) {
  if (!v) return "n/a";
  if (integer) return sign ? fmt::format("{:+.0f}", *v) : fmt::format("{:.0f}", *v);
  return sign ? fmt::format("{:+.4f}", *v) : fmt::format("{:.4f}", *v);
}

std::string csv_number(const std::optional<double>& v) {
  return v ? fmt::format("{}", *v) : "";
}

// The unit a key's suffix names.
std::string unit_of(const std::string& key) {
  auto ends = [&](const char* s) {
    const std::string suffix = s;
    return key.size() > suffix.size() &&
           key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends("_m")) return "m";
  if (ends("_s")) return "s";
  if (ends("_mps")) return "m/s";
  if (ends("_pct")) return "%";
  return "";
}

std::string event_cell(const EventTime& t) {
  switch (t.state) {
    case EventTime::State::kAt:
      return t.detail.empty() ? t.text : fmt::format("{} ({})", t.text, t.detail);
    case EventTime::State::kUnknown:
      return "n/a";
    case EventTime::State::kNone:
      break;
  }
  return "none";
}

std::string markdown(const std::vector<CompareRun>& runs, const std::vector<MetricRow>& metrics,
                     const std::vector<AlignedEvent>& events,
                     const std::vector<plot::FigureFiles>& figures) {
  const size_t n = runs.size();
  std::string md = fmt::format("# Comparison: {}\n\n", summary_string(runs[0].summary, "scenario"));

  // the runs: every string-valued key of any run, and the seed
  std::vector<std::string> keys;
  for (const CompareRun& r : runs) {
    for (const auto& item : r.summary.items()) {
      const std::string key = item.key();
      if ((item.value().is_string() || key == "seed") &&
          std::find(keys.begin(), keys.end(), key) == keys.end()) {
        keys.push_back(key);
      }
    }
  }
  md += "## Runs\n\n| run | directory |";
  for (const std::string& k : keys) md += fmt::format(" {} |", k);
  md += "\n|---|---|";
  for (size_t i = 0; i < keys.size(); ++i) md += "---|";
  md += "\n";
  for (const CompareRun& r : runs) {
    md += fmt::format("| {} | `{}` |", r.label, r.dir.string());
    for (const std::string& k : keys) {
      const auto it = r.summary.find(k);
      std::string cell = "n/a";
      if (it != r.summary.end() && it->is_string()) cell = it->get<std::string>();
      if (it != r.summary.end() && it->is_number()) cell = it->dump();
      md += fmt::format(" {} |", cell);
    }
    md += "\n";
  }

  // the metrics
  md += "\n## Metrics (summary.json)\n\n";
  md += fmt::format(
      "Differences are each run minus {}; n/a: null or absent (a recorded run without ground "
      "truth has no clearance metrics). docs/metrics.md says what each key means.\n\n",
      runs[0].label);
  md += "| metric | unit |";
  for (const CompareRun& r : runs) md += fmt::format(" {} |", r.label);
  for (size_t i = 1; i < n; ++i) md += fmt::format(" {} − {} |", runs[i].label, runs[0].label);
  md += "\n|---|---|";
  for (size_t i = 0; i < 2 * n - 1; ++i) md += "--:|";
  md += "\n";
  for (const MetricRow& m : metrics) {
    md += fmt::format("| {} | {} |", m.key, unit_of(m.key));
    for (size_t i = 0; i < n; ++i) md += " " + md_number(m.values[i], m.integer, false) + " |";
    for (size_t i = 1; i < n; ++i) {
      md += " " + md_number(m.differences[i], m.integer, true) + " |";
    }
    md += "\n";
  }

  // the events
  md += "\n## Events aligned\n\n";
  md += fmt::format(
      "The k-th event of a kind in one run beside the k-th of that kind in the others. "
      "Actuator commands are events.csv's rows (time as printed there, µs); intrusions "
      "(clearance below the safe distance) and contacts (clearance ≤ 0) are read from "
      "trace.csv (0.01 s). none: the run has no such event; n/a: it cannot know (no ground "
      "truth). Differences are each run minus {}, s.\n\n",
      runs[0].label);
  md += "| event |";
  for (const CompareRun& r : runs) md += fmt::format(" {} (s) |", r.label);
  for (size_t i = 1; i < n; ++i) md += fmt::format(" {} − {} (s) |", runs[i].label, runs[0].label);
  md += "\n|---|";
  for (size_t i = 0; i < 2 * n - 1; ++i) md += "--:|";
  md += "\n";
  for (const AlignedEvent& e : events) {
    md += fmt::format("| {} {} |", e.kind, e.occurrence);
    for (const EventTime& t : e.times) md += " " + event_cell(t) + " |";
    for (size_t i = 1; i < n; ++i) {
      md += e.differences[i] ? fmt::format(" {:+.3f} |", *e.differences[i]) : " n/a |";
    }
    md += "\n";
  }

  // the figures
  md += "\n## Figures\n\nThe panels of Fig. 7/8 with every run overlaid (docs/figures.md):\n\n";
  for (const plot::FigureFiles& f : figures) {
    const std::string name = f.png.filename().string();
    md += f.drawn
              ? fmt::format("![{0}]({0})\n", name)
              : fmt::format("- `{}` (not drawn: {})\n", f.script.filename().string(), f.problem);
  }
  return md;
}

std::string metrics_csv(const std::vector<CompareRun>& runs,
                        const std::vector<MetricRow>& metrics) {
  std::string csv = "metric,run,dir,value,difference\n";
  for (const MetricRow& m : metrics) {
    for (size_t i = 0; i < runs.size(); ++i) {
      csv += fmt::format("{},{},{},{},{}\n", m.key, runs[i].label, runs[i].dir.string(),
                         csv_number(m.values[i]), csv_number(m.differences[i]));
    }
  }
  return csv;
}

std::string events_csv(const std::vector<CompareRun>& runs,
                       const std::vector<AlignedEvent>& events) {
  std::string csv = "event,occurrence,run,state,t_s,detail,difference_s\n";
  for (const AlignedEvent& e : events) {
    for (size_t i = 0; i < runs.size(); ++i) {
      const EventTime& t = e.times[i];
      const char* state = t.state == EventTime::State::kAt     ? "at"
                          : t.state == EventTime::State::kNone ? "none"
                                                               : "unknown";
      csv += fmt::format("{},{},{},{},{},{},{}\n", e.kind, e.occurrence, runs[i].label, state,
                         t.state == EventTime::State::kAt ? t.text : "", t.detail,
                         e.differences[i] ? fmt::format("{:.6f}", *e.differences[i]) : "");
    }
  }
  return csv;
}

}  // namespace

CompareRun read_compare_run(const std::filesystem::path& dir, const std::string& label) {
  core::RunDirFiles files = core::read_run_dir(dir);
  CompareRun run;
  run.dir = dir;
  run.label = label;
  run.summary = std::move(files.summary);
  for (const char* key : {"scenario", "algorithm"}) {
    if (summary_string(run.summary, key).empty()) {
      throw core::RunDirError((dir / "summary.json").string(), 0, 0,
                              fmt::format("no \"{}\" (a string) in it", key));
    }
  }
  run.figure.trace = std::move(files.trace);
  if (run.figure.trace.size() < 2) {
    throw core::RunDirError((dir / "trace.csv").string(), 0, 0,
                            "the figures need two rows or more");
  }
  run.events = std::move(files.events);

  FigureRun& f = run.figure;
  f.scenario = summary_string(run.summary, "scenario");
  f.algorithm = summary_string(run.summary, "algorithm");
  f.safe_distance_m = summary_number(run.summary, "safe_distance_m");
  f.min_clearance_m = summary_number(run.summary, "min_clearance_m");
  const double contacts = summary_number(run.summary, "contacts");
  f.contacts = std::isnan(contacts) ? 0 : static_cast<int>(contacts);
  if (!run.events.empty()) f.first_reaction_us = std::llround(run.events.front().t_s * 1e6);
  run.knows_clearance = any_known(f.trace);
  return run;
}

void check_comparable(const std::vector<CompareRun>& runs, bool allow_different_scenarios) {
  if (runs.empty()) return;
  const CompareRun& first = runs.front();
  const std::string scenario = summary_string(first.summary, "scenario");
  const size_t people = first.figure.trace.front().people_m.size();
  for (const CompareRun& r : runs) {
    const std::string other = summary_string(r.summary, "scenario");
    if (other != scenario && !allow_different_scenarios) {
      throw core::RunDirError(
          (r.dir / "summary.json").string(), 0, 0,
          fmt::format("the run is of scenario '{}', but {} is of '{}' (give "
                      "--force-different to compare runs of different scenarios)",
                      other, (first.dir / "summary.json").string(), scenario));
    }
    if (r.figure.trace.front().people_m.size() != people) {
      throw core::RunDirError((r.dir / "trace.csv").string(), 1, 0,
                              fmt::format("{} person(s), but {} has {}: the panels cannot "
                                          "overlay them",
                                          r.figure.trace.front().people_m.size(),
                                          (first.dir / "trace.csv").string(), people));
    }
  }
}

std::vector<MetricRow> metric_rows(const std::vector<CompareRun>& runs) {
  std::vector<MetricRow> rows;
  for (const CompareRun& r : runs) {
    for (const auto& item : r.summary.items()) {
      const std::string key = item.key();
      if (key == "seed" || !(item.value().is_number() || item.value().is_null())) continue;
      if (std::any_of(rows.begin(), rows.end(), [&](const MetricRow& m) { return m.key == key; }))
        continue;
      rows.push_back({key, true, {}, {}});
    }
  }
  for (MetricRow& m : rows) {
    for (const CompareRun& r : runs) {
      const auto it = r.summary.find(m.key);
      if (it != r.summary.end() && it->is_number()) {
        m.values.push_back(it->get<double>());
        m.integer = m.integer && it->is_number_integer();
      } else {
        m.values.push_back(std::nullopt);
      }
    }
    for (const std::optional<double>& v : m.values) {
      m.differences.push_back(v && m.values[0] ? std::optional<double>(*v - *m.values[0])
                                               : std::nullopt);
    }
  }
  // a key that is null in every run (nothing known anywhere) stays: it says so
  return rows;
}

std::vector<AlignedEvent> align_events(const std::vector<CompareRun>& runs) {
  std::vector<std::vector<std::pair<std::string, std::vector<EventTime>>>> per_run;
  for (const CompareRun& r : runs) per_run.push_back(run_events(r));
  std::vector<AlignedEvent> out;
  const size_t kinds = per_run.empty() ? 0 : per_run[0].size();
  for (size_t k = 0; k < kinds; ++k) {
    size_t most = 0;
    for (const auto& events : per_run) most = std::max(most, events[k].second.size());
    const std::string& kind = per_run[0][k].first;
    const bool ground_truth = kind == "intrusion" || kind == "contact";
    for (size_t j = 0; j < most; ++j) {
      AlignedEvent e;
      e.kind = kind;
      e.occurrence = static_cast<int>(j) + 1;
      for (size_t i = 0; i < runs.size(); ++i) {
        const auto& list = per_run[i][k].second;
        if (j < list.size()) {
          e.times.push_back(list[j]);
        } else if (ground_truth && !runs[i].knows_clearance) {
          e.times.push_back({EventTime::State::kUnknown, 0.0, "", ""});
        } else {
          e.times.push_back({});
        }
      }
      for (const EventTime& t : e.times) {
        const bool both =
            t.state == EventTime::State::kAt && e.times[0].state == EventTime::State::kAt;
        e.differences.push_back(both ? std::optional<double>(t.t_s - e.times[0].t_s)
                                     : std::nullopt);
      }
      out.push_back(std::move(e));
    }
  }
  // a run that cannot know its intrusions still gets a row saying so
  for (const char* kind : {"intrusion", "contact"}) {
    const bool listed =
        std::any_of(out.begin(), out.end(), [&](const AlignedEvent& e) { return e.kind == kind; });
    const bool unknown = std::any_of(runs.begin(), runs.end(),
                                     [](const CompareRun& r) { return !r.knows_clearance; });
    if (listed || !unknown) continue;
    AlignedEvent e;
    e.kind = kind;
    for (const CompareRun& r : runs) {
      e.times.push_back(r.knows_clearance ? EventTime{}
                                          : EventTime{EventTime::State::kUnknown, 0.0, "", ""});
      e.differences.push_back(std::nullopt);
    }
    out.push_back(std::move(e));
  }
  // in time order: by the first run that has the event, ties kept in kind order
  auto when = [](const AlignedEvent& e) {
    for (const EventTime& t : e.times) {
      if (t.state == EventTime::State::kAt) return t.t_s;
    }
    return std::numeric_limits<double>::infinity();
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const AlignedEvent& a, const AlignedEvent& b) { return when(a) < when(b); });
  return out;
}

ComparisonFiles write_comparison(const std::filesystem::path& out, const core::Scenario& scenario,
                                 const std::vector<CompareRun>& runs,
                                 const RunFigureOptions& options) {
  const std::vector<MetricRow> metrics = metric_rows(runs);
  const std::vector<AlignedEvent> events = align_events(runs);
  std::filesystem::create_directories(out);
  ComparisonFiles files;
  files.markdown = out / "compare.md";
  files.metrics = out / "compare.csv";
  files.events = out / "compare-events.csv";
  files.figures = detail::draw_overlaid_panels(out, scenario, runs, options);
  io::write_file_atomic(files.metrics, metrics_csv(runs, metrics));
  io::write_file_atomic(files.events, events_csv(runs, events));
  io::write_file_atomic(files.markdown, markdown(runs, metrics, events, files.figures));
  return files;
}

}  // namespace hribench::repro
