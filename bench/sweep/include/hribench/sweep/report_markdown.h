// report.md of a sweep, one function per section. write_sweep_report (report.h) is what
// the commands use; the sections are public so that tests can check one on hand-made rows.
#ifndef HRIBENCH_SWEEP_REPORT_MARKDOWN_H_
#define HRIBENCH_SWEEP_REPORT_MARKDOWN_H_

#include <cstddef>
#include <string>
#include <vector>

#include "hribench/sweep/spec.h"
#include "hribench/sweep/sweep_stats.h"

namespace hribench::sweep {

/// A figure the report links, or a varied parameter that is not plotted.
struct ReportFigure {
  std::string vary_path;  ///< The varied parameter on the x axis.
  std::string stem;       ///< "figures/NAME" (NAME.png beside the report); empty: not drawn.
  std::string label;      ///< The metric's axis label, when drawn.
  std::string why_not;    ///< Why the parameter is not plotted, when not drawn.
  /// The grid values the x axis numbers 1, 2, ... (as results.csv holds them) when there
  /// are too many to name under the ticks; empty when the ticks name the values.
  std::vector<std::string> tick_values;
};

// Each section ends in a blank line; one that does not apply to the sweep is empty.

/// The title, what ran (runs, points, algorithms, seed, version, base scenario), a note
/// when the report covers `num_rows` of fewer runs or a shard, and how to read the rest.
std::string report_intro_section(const Sweep& sweep, size_t num_rows, const Shard& shard);

/// "What varies": one line per vary entry (empty without vary entries).
std::string what_varies_section(const Sweep& sweep);

/// "Grid points": the grid values of every point (empty with a single point).
std::string grid_points_section(const Sweep& sweep);

/// "Key metrics by algorithm and grid point": estimate [95% interval] of the contact rate,
/// minimum clearance, contact time, time unsafe, reaction latency and unanswered rate, per
/// point and pooled ("all", left out with a single point). Rates have two decimals, means
/// three; a cell without values is "n/a".
std::string key_metrics_section(const Sweep& sweep, const SweepStats& stats);

/// "Paired differences: B - A" of comparison `k` (an index into stats.paired), over the key
/// metrics; bold where the interval excludes 0, with enough digits to show the difference
/// (paired_text), and "no difference" where it is below 1e-6.
std::string paired_differences_section(const Sweep& sweep, const SweepStats& stats, size_t k);

/// One paired difference as the report prints it: "+0.012 [0.004, 0.020]" (three decimals,
/// two for rates, more when the numbers are smaller than that shows: two significant digits
/// of the largest), in bold when the interval excludes 0; rates add "(x:y)", the replicates
/// where only the algorithm (x) or only the reference (y) had the event. "no difference"
/// when the mean and both ends are below 1e-6 in magnitude (a micrometre or microsecond:
/// the runs' arithmetic, not a result); "n/a" without pairs. Never "-0.000".
std::string paired_text(const PairedEstimate& e, bool is_rate);

/// "Every metric": one table per algorithm, every rate and metric per point.
std::string every_metric_section(const Sweep& sweep, const SweepStats& stats);

/// "Figures": the drawn figures and the parameters not plotted (empty with none).
std::string figures_section(const std::vector<ReportFigure>& figures);

/// The whole report.md: the sections above in order, paired differences for each of
/// Sweep::comparisons() (every pair, or every algorithm against the baseline).
std::string report_markdown(const Sweep& sweep, const SweepStats& stats, size_t num_rows,
                            const Shard& shard, const std::vector<ReportFigure>& figures);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_REPORT_MARKDOWN_H_
