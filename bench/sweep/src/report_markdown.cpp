// report.md of a sweep, one function per section.
#include "hribench/sweep/report_markdown.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "hribench/core/version.h"
#include "hribench/sweep/stats.h"

namespace hribench::sweep {
namespace {

/// A metric the report tables show, with its unit for headings.
struct TableMetric {
  const char* name;
  const char* label;
};
constexpr TableMetric kTableMetrics[] = {
    {"contact_rate", "contact rate"},
    {"min_clearance_m", "min clearance (m)"},
    {"contact_time_s", "contact time (s)"},
    {"time_unsafe_s", "time unsafe (s)"},
    {"reaction_latency_s", "reaction latency (s)"},
    {"unanswered_rate", "unanswered rate"},
};

std::string alg_name(const Sweep& sweep, size_t a) {
  return controller::algorithm_name(sweep.study.algorithms[a]);
}

/// A point's name in the tables; the pooled index (num_points()) is "all".
std::string point_name(const Sweep& sweep, size_t p) {
  return p == sweep.num_points() ? std::string("all") : fmt::format("{}", p);
}

/// Whether the tables have a row or column for point `p`: the pooled one only when there
/// is more than one point (with one, it would repeat point 0).
bool shown(const Sweep& sweep, size_t p) {
  return !(p == sweep.num_points() && sweep.num_points() == 1);
}

std::string num(double v, int digits = 3) {
  if (std::isnan(v)) return "n/a";
  return fmt::format("{:.{}f}", v, digits);
}

std::string cell_text(const CellEstimate& e) {
  if (e.n == 0) return "n/a";
  const int d = e.is_rate ? 2 : 3;
  return fmt::format("{} [{}, {}]", num(e.estimate, d), num(e.lo, d), num(e.hi, d));
}

/// Paired differences smaller than this in every number read "no difference".
constexpr double kNoDifference = 1e-6;

/// `v` at `digits` decimals, without the sign of a value that prints as zero.
std::string signed_num(double v, int digits, bool plus) {
  std::string s = num(v, digits);
  if (s.find_first_not_of("-0.") == std::string::npos) return s[0] == '-' ? s.substr(1) : s;
  return plus && v > 0.0 ? "+" + s : s;
}

}  // namespace

std::string paired_text(const PairedEstimate& e, bool is_rate) {
  if (e.pairs == 0) return "n/a";
  // below a micrometre (or microsecond) a difference is the runs' arithmetic, not a result:
  // the trace prints positions to 0.1 mm and the physics steps 1 ms
  const double big = std::max({std::abs(e.mean_diff), std::abs(e.lo), std::abs(e.hi)});
  if (big < kNoDifference) return "no difference";
  // enough decimals for two significant digits of the largest magnitude shown
  int d = is_rate ? 2 : 3;
  if (big > 0.0 && big < 0.1)
    d = std::clamp(static_cast<int>(std::ceil(-std::log10(big))) + 1, d, 7);
  // an interval that excludes zero is a difference the sweep resolves
  const bool resolved = e.lo > 0.0 || e.hi < 0.0;
  std::string s = fmt::format("{} [{}, {}]", signed_num(e.mean_diff, d, true),
                              signed_num(e.lo, d, false), signed_num(e.hi, d, false));
  if (is_rate) s += fmt::format(" ({}:{})", e.only_algorithm, e.only_reference);
  return resolved ? "**" + s + "**" : s;
}

std::string report_intro_section(const Sweep& sweep, size_t num_rows, const Shard& shard) {
  const size_t algs = sweep.study.algorithms.size();
  std::string md = fmt::format("# Sweep report: {}\n\n", sweep.study.name);
  std::string alg_list;
  for (size_t a = 0; a < algs; ++a)
    alg_list += fmt::format("{}{}", a ? ", " : "", alg_name(sweep, a));
  md += fmt::format(
      "{} runs: {} grid point(s) x {} run(s) per point x {} algorithm(s) ({}); sweep seed {}; "
      "hribench {}. The base scenario is `{}`; `sweep.expanded.yaml` has every value.\n\n",
      sweep.num_runs(), sweep.num_points(), sweep.runs_per_point, algs, alg_list, sweep.study.seed,
      core::kVersion, sweep.study.scenario.name);
  if (!shard.whole() || num_rows != sweep.num_runs()) {
    md += fmt::format(
        "**Partial: shard {}/{}, {} of the sweep's {} runs.** `hribench merge` combines the "
        "shards into the full report.\n\n",
        shard.index, shard.count, num_rows, sweep.num_runs());
  }
  md +=
      "How to read it: every interval is 95%. Rates (the share of runs with a contact, with "
      "an intrusion the robot never answered, with an obstacle contact) use the Wilson score "
      "interval; means use a percentile bootstrap (" +
      fmt::format("{}", kBootstrapResamples) +
      " resamples, seeded by the sweep, so the same results give the same report). "
      "`reaction_latency_s` is averaged over the runs that have one (n in stats.csv). Every "
      "algorithm runs the same replicates (same grid point, drawn values and seed), so "
      "algorithms are compared pairwise, replicate by replicate. stats.csv and paired.csv "
      "hold every metric.\n\n";
  return md;
}

std::string what_varies_section(const Sweep& sweep) {
  if (sweep.vary.empty()) return "";
  std::string md = "## What varies\n\n| path | how |\n|---|---|\n";
  for (const auto& v : sweep.vary) {
    std::string how;
    if (v.kind == VaryKind::kGrid) {
      for (size_t g = 0; g < v.grid.size(); ++g) {
        how += fmt::format("{}{}", g ? ", " : "grid: ", value_cell(v.grid[g]));
      }
    } else if (v.kind == VaryKind::kUniform) {
      how = fmt::format("uniform in [{}, {}], drawn per replicate", v.lo, v.hi);
    } else {
      how = fmt::format("uniform in the disc of radius {} m around [{}, {}], per replicate",
                        v.radius_m, v.center_x, v.center_y);
    }
    md += fmt::format("| `{}` | {} |\n", v.path, how);
  }
  md += "\n";
  return md;
}

std::string grid_points_section(const Sweep& sweep) {
  const size_t points = sweep.num_points();
  if (points <= 1) return "";
  std::string md = "## Grid points\n\n| point |";
  for (const auto& v : sweep.vary) {
    if (v.kind == VaryKind::kGrid) md += fmt::format(" `{}` |", v.path);
  }
  md += "\n|---|";
  for (const auto& v : sweep.vary) {
    if (v.kind == VaryKind::kGrid) md += "---|";
  }
  md += "\n";
  for (size_t p = 0; p < points; ++p) {
    const auto idx = sweep.grid_indices(p);
    md += fmt::format("| {} |", p);
    for (size_t j = 0; j < sweep.vary.size(); ++j) {
      if (sweep.vary[j].kind == VaryKind::kGrid) {
        md += fmt::format(" {} |", value_cell(sweep.vary[j].grid[idx[j]]));
      }
    }
    md += "\n";
  }
  md += "\n";
  return md;
}

std::string key_metrics_section(const Sweep& sweep, const SweepStats& stats) {
  std::string md =
      "## Key metrics by algorithm and grid point\n\nEstimate [95% interval].\n\n"
      "| point | algorithm | n |";
  for (const auto& km : kTableMetrics) md += fmt::format(" {} |", km.label);
  md += "\n|---|---|---|";
  for (size_t i = 0; i < std::size(kTableMetrics); ++i) md += "---|";
  md += "\n";
  for (size_t p = 0; p <= sweep.num_points(); ++p) {
    if (!shown(sweep, p)) continue;
    for (size_t a = 0; a < sweep.study.algorithms.size(); ++a) {
      const auto& cells = stats.cells[a][p];
      md += fmt::format("| {} | {} | {} |", point_name(sweep, p), alg_name(sweep, a),
                        cells[stats.index("contact_rate")].n);
      for (const auto& km : kTableMetrics)
        md += fmt::format(" {} |", cell_text(cells[stats.index(km.name)]));
      md += "\n";
    }
  }
  md += "\n";
  return md;
}

std::string paired_differences_section(const Sweep& sweep, const SweepStats& stats, size_t k) {
  const PairedComparison& pc = stats.paired[k];
  const std::string b = alg_name(sweep, pc.algorithm), ref = alg_name(sweep, pc.reference);
  std::string md = fmt::format(
      "## Paired differences: {} - {}\n\nMean over replicates of ({} - {}) [95% bootstrap "
      "interval]; **bold** when the interval excludes 0; \"no difference\" when it is "
      "below 1e-6 (a micrometre, a microsecond). For rates, (x:y) counts the replicates where only "
      "{} (x) or only {} (y) had "
      "the event.\n\n| point | pairs |",
      b, ref, b, ref, b, ref);
  for (const auto& km : kTableMetrics) md += fmt::format(" {} |", km.label);
  md += "\n|---|---|";
  for (size_t i = 0; i < std::size(kTableMetrics); ++i) md += "---|";
  md += "\n";
  for (size_t p = 0; p <= sweep.num_points(); ++p) {
    if (!shown(sweep, p)) continue;
    const auto& pe = pc.by_point[p];
    md += fmt::format("| {} | {} |", point_name(sweep, p), pe[stats.index("contact_rate")].pairs);
    for (const auto& km : kTableMetrics) {
      const size_t m = stats.index(km.name);
      md += fmt::format(" {} |", paired_text(pe[m], m < stats.num_rates));
    }
    md += "\n";
  }
  md += "\n";
  return md;
}

std::string every_metric_section(const Sweep& sweep, const SweepStats& stats) {
  const size_t points = sweep.num_points();
  // the numbers of stats.csv, for reading
  std::string md =
      "## Every metric\n\nMean [95% bootstrap interval] per grid point (rates: Wilson); "
      "docs/metrics.md defines them.\n\n";
  for (size_t a = 0; a < sweep.study.algorithms.size(); ++a) {
    md += fmt::format("### {}\n\n| metric |", alg_name(sweep, a));
    const size_t columns = points == 1 ? 1 : points + 1;
    for (size_t p = 0; p < columns; ++p) {
      md += p == points ? std::string(" all points |") : fmt::format(" point {} |", p);
    }
    md += "\n|---|";
    for (size_t p = 0; p < columns; ++p) md += "---|";
    md += "\n";
    for (size_t m = 0; m < stats.names.size(); ++m) {
      md += fmt::format("| `{}` |", stats.names[m]);
      for (size_t p = 0; p < columns; ++p)
        md += fmt::format(" {} |", cell_text(stats.cells[a][p][m]));
      md += "\n";
    }
    md += "\n";
  }
  return md;
}

std::string figures_section(const std::vector<ReportFigure>& figures) {
  if (figures.empty()) return "";
  std::string md =
      "## Figures\n\nEach point pools every run at that value of the parameter (over the "
      "other parameters); error bars are 95% intervals. The gnuplot scripts and their data "
      "are in figures/ (redraw with `gnuplot NAME.gp` there).\n\n";
  const std::string* keyed = nullptr;  // the parameter whose numbering is listed already
  for (const auto& f : figures) {
    if (f.stem.empty()) {
      md += fmt::format("- `{}` is not plotted: {}.\n", f.vary_path, f.why_not);
    } else {
      if (!f.tick_values.empty() && (keyed == nullptr || *keyed != f.vary_path)) {
        md += fmt::format("The figures against `{}` number its {} grid values:", f.vary_path,
                          f.tick_values.size());
        for (size_t g = 0; g < f.tick_values.size(); ++g) {
          md += fmt::format("{} {} = `{}`", g ? "," : "", g + 1, f.tick_values[g]);
        }
        md += ".\n\n";
        keyed = &f.vary_path;
      }
      md += fmt::format("![{} against {}]({}.png)\n\n", f.label, f.vary_path, f.stem);
    }
  }
  return md;
}

std::string report_markdown(const Sweep& sweep, const SweepStats& stats, size_t num_rows,
                            const Shard& shard, const std::vector<ReportFigure>& figures) {
  std::string md = report_intro_section(sweep, num_rows, shard);
  md += what_varies_section(sweep);
  md += grid_points_section(sweep);
  md += key_metrics_section(sweep, stats);
  for (size_t k = 0; k < stats.paired.size(); ++k)
    md += paired_differences_section(sweep, stats, k);
  md += every_metric_section(sweep, stats);
  md += figures_section(figures);
  return md;
}

}  // namespace hribench::sweep
