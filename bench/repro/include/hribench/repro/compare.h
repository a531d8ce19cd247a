// Runs of one scenario side by side (`hribench compare`): a real run against a simulated one,
// native against FIL, one algorithm against another. The metrics of summary.json with their
// differences, the event sequences aligned, and the Fig. 7/8 panels with every run overlaid
// on the same axes (docs/lab.md, docs/figures.md).
#ifndef HRIBENCH_REPRO_COMPARE_H_
#define HRIBENCH_REPRO_COMPARE_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hribench/core/run_dir_reader.h"
#include "hribench/core/scenario.h"
#include "hribench/plot/gnuplot.h"
#include "hribench/repro/figure_data.h"

namespace hribench::repro {

/// One run directory, read for a comparison.
struct CompareRun {
  std::filesystem::path dir;           ///< As given.
  std::string label;                   ///< "A", "B", ... in the order given.
  nlohmann::ordered_json summary;      ///< DIR/summary.json, keys in file order.
  std::vector<core::EventRow> events;  ///< DIR/events.csv.
  /// The trace (DIR/trace.csv) and what the panels need of summary.json and events.csv.
  /// A metric that is null (a recorded run without ground truth) is NaN here.
  FigureRun figure;
  /// Whether the trace knows the clearance (false: every clearance_m field is empty).
  bool knows_clearance = true;
};

/// Reads DIR/summary.json (core::read_summary_json), DIR/trace.csv (core::read_trace_csv)
/// and DIR/events.csv (core::read_events_csv). Throws core::InputError naming the file (and
/// its line and column where there is one): a directory that does not exist, a file that is
/// missing or malformed, a summary.json without "scenario" or "algorithm", or a trace of
/// fewer than two rows.
CompareRun read_compare_run(const std::filesystem::path& dir, const std::string& label);

/// Refuses runs that cannot be overlaid: a different number of people than the first run
/// (always), or another scenario than the first run's unless `allow_different_scenarios`.
/// Throws core::InputError naming the second run's summary.json or trace.csv.
void check_comparable(const std::vector<CompareRun>& runs, bool allow_different_scenarios);

/// One metric of summary.json across the runs.
struct MetricRow {
  std::string key;                            ///< summary.json key, e.g. "min_clearance_m".
  bool integer = false;                       ///< A count (every known value an integer).
  std::vector<std::optional<double>> values;  ///< Per run; nullopt: null or absent ("n/a").
  /// Run i minus the first run, per run (the first's is 0); nullopt when either is n/a.
  std::vector<std::optional<double>> differences;
};

/// Every numeric summary.json key of any run except "seed", in the first run's file order
/// (keys only later runs have come after, in their order). A key whose value is a string
/// (scenario, algorithm, runner, version, pose) is not a metric: runs_table shows it.
std::vector<MetricRow> metric_rows(const std::vector<CompareRun>& runs);

/// What happened when, for the event alignment.
struct EventTime {
  enum class State {
    kAt,       ///< At t_s.
    kNone,     ///< The run has no such event.
    kUnknown,  ///< The run cannot know (no ground truth for an intrusion or contact).
  } state = State::kNone;
  double t_s = 0.0;    ///< kAt: when, s.
  std::string text;    ///< kAt: the time as its file prints it (events.csv, trace.csv).
  std::string detail;  ///< The command (arm "117/128", base "+N"), or empty.
};

/// The k-th event of one kind, in every run.
struct AlignedEvent {
  /// "intrusion" (clearance below the safe distance, from trace.csv), "arm tilt" (an arm
  /// command away from upright), "arm upright", "base move" (a non-zero drive), "base
  /// stop" (from events.csv) or "contact" (clearance <= 0, from trace.csv).
  std::string kind;
  int occurrence = 1;            ///< 1-based: the k-th of its kind in each run.
  std::vector<EventTime> times;  ///< Per run.
  /// Run i minus the first run, s, per run (the first's is 0); nullopt unless both are kAt.
  std::vector<std::optional<double>> differences;
};

/// The events of every run matched by kind and occurrence (the k-th arm tilt of A with the
/// k-th arm tilt of B), ordered by their time in the first run that has them.
std::vector<AlignedEvent> align_events(const std::vector<CompareRun>& runs);

/// What write_comparison left on disk.
struct ComparisonFiles {
  std::filesystem::path markdown;          ///< compare.md: the runs, metrics and events tables.
  std::filesystem::path metrics;           ///< compare.csv: metric,run,label,value,difference.
  std::filesystem::path events;            ///< compare-events.csv: the aligned events.
  std::vector<plot::FigureFiles> figures;  ///< paths, clearance, reaction (overlaid).
};

/// Writes into `out`: compare.md, compare.csv, compare-events.csv; a folder per run (A/,
/// B/, ...) with a copy of its trace.csv and its figure data (write_run_figure_data), and
/// the overlaid panels paths, clearance and reaction, which read them. `scenario` gives the
/// geometry (radii, sensor cones). Check the runs (check_comparable) first.
ComparisonFiles write_comparison(const std::filesystem::path& out, const core::Scenario& scenario,
                                 const std::vector<CompareRun>& runs,
                                 const RunFigureOptions& options = {});

}  // namespace hribench::repro

#endif  // HRIBENCH_REPRO_COMPARE_H_
