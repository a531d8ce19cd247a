// Sweep statistics and report.md, stats.csv, paired.csv and the figures.
#include "hribench/sweep/report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "hribench/core/version.h"
#include "hribench/io/files.h"
#include "hribench/plot/gnuplot.h"

namespace hribench::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Salts of the bootstrap streams (cells, paired differences, figures), so no two share
/// a stream with each other or with the run seeds.
constexpr uint64_t kCellSalt = 0xce11'5eed'0000'0001ULL;
constexpr uint64_t kPairSalt = 0x9a12'5eed'0000'0002ULL;
constexpr uint64_t kFigureSalt = 0xf16a'5eed'0000'0003ULL;
/// Bins of a figure against a `uniform` parameter.
constexpr size_t kUniformBins = 5;

/// A metric the report tables show, with its unit for headings.
struct KeyMetric {
  const char* name;
  const char* label;
};
constexpr KeyMetric kTableMetrics[] = {
    {"contact_rate", "contact rate"},
    {"min_clearance_m", "min clearance (m)"},
    {"contact_time_s", "contact time (s)"},
    {"time_unsafe_s", "time unsafe (s)"},
    {"reaction_latency_s", "reaction latency (s)"},
    {"unanswered_rate", "unanswered rate"},
};
/// The metrics plotted against each varied parameter, with their y axis labels.
/// The metrics plotted against each varied parameter: y axis labels with units.
constexpr KeyMetric kFigureMetrics[] = {
    {"contact_rate", "contact rate (share of runs with a contact)"},
    {"min_clearance_m", "minimum clearance, rim to body (m)"},
    {"time_unsafe_s", "time inside the safe distance (s)"},
};
/// Figure titles, in kFigureMetrics order.
constexpr const char* kFigureTitles[] = {"contact rate", "minimum clearance",
                                         "time inside the safe distance"};

std::optional<double> parse_double(const std::string& s) {
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

/// The rows as numbers: values[i][m] for metric m (rates first, then the metrics).
struct Table {
  std::vector<std::string> names;  ///< Rate names, then metric names.
  size_t num_rates = 0;
  struct Row {
    size_t replicate = 0, point = 0, algorithm = 0;
    std::vector<std::optional<double>> values;
    std::vector<std::string> varied;  ///< The varied cells, as written.
  };
  std::vector<Row> rows;

  size_t index(const std::string& name) const {
    return static_cast<size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  }
};

Table make_table(const Sweep& sweep, const std::vector<ResultRow>& rows) {
  Table t;
  const auto& metrics = result_metric_names();
  for (const auto& r : report_rates()) t.names.push_back(r.name);
  t.num_rates = t.names.size();
  for (const auto& m : metrics) t.names.push_back(m);
  std::vector<size_t> rate_source;
  for (const auto& r : report_rates()) {
    rate_source.push_back(
        static_cast<size_t>(std::find(metrics.begin(), metrics.end(), r.metric) - metrics.begin()));
  }
  const size_t first_metric = kResultsKeyColumns + sweep.vary.size();
  const size_t algs = sweep.algorithms.size();
  const size_t reps = static_cast<size_t>(sweep.runs_per_point);
  for (const auto& row : rows) {
    Table::Row out;
    out.replicate = row.run_id / algs;
    out.algorithm = row.run_id % algs;
    out.point = out.replicate / reps;
    std::vector<std::optional<double>> m(metrics.size());
    for (size_t i = 0; i < metrics.size(); ++i) m[i] = parse_double(row.cells[first_metric + i]);
    for (size_t i = 0; i < rate_source.size(); ++i) {
      const auto& v = m[rate_source[i]];
      out.values.push_back(v ? std::optional<double>(*v > 0.0 ? 1.0 : 0.0) : std::nullopt);
    }
    for (auto& v : m) out.values.push_back(v);
    out.varied.assign(row.cells.begin() + static_cast<std::ptrdiff_t>(kResultsKeyColumns),
                      row.cells.begin() + static_cast<std::ptrdiff_t>(first_metric));
    t.rows.push_back(std::move(out));
  }
  // run_id order: the bootstrap resamples by position, so the order must not depend on
  // which thread or shard finished first
  std::sort(t.rows.begin(), t.rows.end(), [algs](const Table::Row& a, const Table::Row& b) {
    return a.replicate * algs + a.algorithm < b.replicate * algs + b.algorithm;
  });
  return t;
}

CellEstimate estimate(const std::string& name, bool is_rate, const std::vector<double>& v,
                      uint64_t seed) {
  CellEstimate e;
  e.metric = name;
  e.is_rate = is_rate;
  e.n = v.size();
  if (is_rate) {
    size_t k = 0;
    for (double x : v) k += x > 0.5 ? 1 : 0;
    const RateEstimate r = wilson_interval(k, v.size());
    e.estimate = r.rate;
    e.lo = r.lo;
    e.hi = r.hi;
  } else {
    const MeanEstimate m = bootstrap_mean(v, seed);
    e.estimate = m.mean;
    e.lo = m.lo;
    e.hi = m.hi;
  }
  return e;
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

std::string paired_text(const PairedEstimate& e, bool is_rate) {
  if (e.pairs == 0) return "n/a";
  const int d = is_rate ? 2 : 3;
  // an interval that excludes zero is a difference the sweep resolves
  const bool resolved = e.lo > 0.0 || e.hi < 0.0;
  std::string s = fmt::format("{}{} [{}, {}]", e.mean_diff > 0 ? "+" : "", num(e.mean_diff, d),
                              num(e.lo, d), num(e.hi, d));
  if (is_rate) s += fmt::format(" ({}:{})", e.only_algorithm, e.only_reference);
  return resolved ? "**" + s + "**" : s;
}

std::string shortest(double v) {
  return std::isnan(v) ? "" : fmt::format("{}", v);
}

/// A file-name-safe form of a scenario path: humans[0].start -> humans0.start.
std::string path_stem(const std::string& path) {
  std::string s;
  for (char c : path) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.') s += c;
  }
  return s;
}

/// The unit a key's suffix names, for axis labels.
std::string unit_of(const std::string& path) {
  const auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (ends("_mps")) return " (m/s)";
  if (ends("_m")) return " (m)";
  if (ends("_s")) return " (s)";
  if (ends("_deg")) return " (deg)";
  if (ends("_prob")) return " (probability)";
  if (ends("_c")) return " (deg C)";
  return "";
}

/// The x positions and labels a figure groups runs by, for vary entry j.
struct Axis {
  bool usable = false;
  bool numeric = true;              ///< x positions are the values themselves.
  std::vector<double> x;            ///< One per group.
  std::vector<std::string> labels;  ///< One per group.
  std::string why_not;              ///< When not usable.
};

Axis axis_for(const Sweep& sweep, size_t j) {
  const VarySpec& v = sweep.vary[j];
  Axis a;
  if (v.kind == VaryKind::kGrid) {
    a.usable = v.grid.size() > 1;
    if (!a.usable) a.why_not = "a single value, the same for every run";
    for (size_t g = 0; g < v.grid.size(); ++g) {
      const std::string label = value_cell(v.grid[g]);
      const auto d = v.grid[g].IsScalar() ? parse_double(label) : std::nullopt;
      if (!d) a.numeric = false;
      a.x.push_back(d ? *d : static_cast<double>(g));
      a.labels.push_back(label);
    }
    if (!a.numeric) {
      for (size_t g = 0; g < a.x.size(); ++g) a.x[g] = static_cast<double>(g);
    }
  } else if (v.kind == VaryKind::kUniform) {
    a.usable = v.hi > v.lo;
    if (!a.usable) a.why_not = "a zero-width range";
    for (size_t b = 0; b < kUniformBins; ++b) {
      const double c = v.lo + (v.hi - v.lo) * (static_cast<double>(b) + 0.5) / kUniformBins;
      a.x.push_back(c);
      a.labels.push_back(shortest(c));
    }
  } else {
    a.why_not = "a point drawn in a disc (no single axis)";
  }
  return a;
}

/// The group of a row on axis j, or nullopt.
std::optional<size_t> group_of(const Sweep& sweep, size_t j, const Table::Row& row) {
  const VarySpec& v = sweep.vary[j];
  if (v.kind == VaryKind::kGrid) return sweep.grid_indices(row.point)[j];
  const auto d = parse_double(row.varied[j]);
  if (!d || !(v.hi > v.lo)) return std::nullopt;
  const double f = (*d - v.lo) / (v.hi - v.lo);
  return std::min(kUniformBins - 1, static_cast<size_t>(std::max(0.0, f) * kUniformBins));
}

/// Draws one figure: metric m against vary entry j, one line per algorithm; returns the
/// file stem (relative to DIR) when drawn or kept.
std::string draw_metric_figure(const std::filesystem::path& dir, const Sweep& sweep, const Table& t,
                               size_t j, const Axis& axis, const KeyMetric& km, const char* title,
                               size_t figure_index) {
  const size_t m = t.index(km.name);
  const bool is_rate = m < t.num_rates;
  const size_t algs = sweep.algorithms.size();
  const size_t groups = axis.x.size();
  std::vector<std::vector<std::vector<double>>> values(algs,
                                                       std::vector<std::vector<double>>(groups));
  for (const auto& row : t.rows) {
    const auto g = group_of(sweep, j, row);
    if (g && row.values[m]) values[row.algorithm][*g].push_back(*row.values[m]);
  }
  // data: x, label, then (estimate, lo, hi, n) per algorithm
  const double span = groups > 1 ? (axis.x.back() - axis.x.front()) : 1.0;
  const double dx = algs > 1 ? 0.012 * (span == 0.0 ? 1.0 : std::abs(span)) : 0.0;
  std::string data = "# x\tlabel";
  for (size_t a = 0; a < algs; ++a) {
    const std::string n = controller::algorithm_name(sweep.algorithms[a]);
    data += fmt::format("\t{0}_estimate\t{0}_lo\t{0}_hi\t{0}_n", n);
  }
  data += "\n";
  for (size_t g = 0; g < groups; ++g) {
    data += fmt::format("{}\t\"{}\"", shortest(axis.x[g]), axis.labels[g]);
    for (size_t a = 0; a < algs; ++a) {
      const CellEstimate e = estimate(
          km.name, is_rate, values[a][g],
          derive_seed(sweep.seed ^ kFigureSalt, figure_index * 1'000'003 + a * groups + g));
      if (e.n == 0) {
        data += "\tNaN\tNaN\tNaN\t0";
      } else {
        data += fmt::format("\t{}\t{}\t{}\t{}", shortest(e.estimate), shortest(e.lo),
                            shortest(e.hi), e.n);
      }
    }
    data += "\n";
  }
  const std::string stem = fmt::format("{}-vs-{}", km.name, path_stem(sweep.vary[j].path));
  const std::filesystem::path fig_dir = dir / "figures";
  std::filesystem::create_directories(fig_dir);
  io::write_file_atomic(fig_dir / (stem + ".dat"), data, io::Durability::kSynced);

  const VarySpec& v = sweep.vary[j];
  std::string body = "set termoption noenhanced\n";
  body += fmt::format("set title \"{}: {}\\n(error bars: 95% {} interval)\"\n", sweep.name, title,
                      is_rate ? "Wilson" : "bootstrap");
  body += fmt::format(
      "set xlabel \"{}{}{}\"\n", v.path, unit_of(v.path),
      v.kind == VaryKind::kUniform ? fmt::format(", drawn uniformly; {} bins", kUniformBins) : "");
  body += fmt::format("set ylabel \"{}\"\n", km.label);
  body += "set key below horizontal\nset grid\nset datafile missing 'NaN'\n";
  body += "set datafile separator '\\t'\n";
  if (is_rate) body += "set yrange [-0.05:1.05]\n";
  const double lo = axis.x.front(), hi = axis.x.back();
  const double pad = groups > 1 ? 0.08 * std::abs(hi - lo) : 0.5;
  body += fmt::format("set xrange [{}:{}]\n", shortest(std::min(lo, hi) - pad),
                      shortest(std::max(lo, hi) + pad));
  body += "set offsets 0, 0, graph 0.05, graph 0.05\n";
  if (!axis.numeric) body += "set xtics rotate by -20\n";
  body += "plot ";
  for (size_t a = 0; a < algs; ++a) {
    const size_t c = 3 + 4 * a;
    const double off = (static_cast<double>(a) - 0.5 * static_cast<double>(algs - 1)) * dx;
    body += fmt::format(
        "{}'{}.dat' using ($1{:+}):{}:{}:{}{} with yerrorlines lw 2 pt {} ps 1.2 "
        "title '{}'",
        a ? ", \\\n     " : "", stem, off, c, c + 1, c + 2, axis.numeric ? "" : ":xtic(2)",
        7 + 2 * static_cast<int>(a), controller::algorithm_name(sweep.algorithms[a]));
  }
  body += "\n";
  plot::draw_figure(fig_dir / stem, body);
  return "figures/" + stem;
}

}  // namespace

const std::vector<RateDef>& report_rates() {
  static const std::vector<RateDef> rates = {
      {"contact_rate", "contacts", "contact rate"},
      {"unanswered_rate", "unanswered_intrusions", "unanswered rate"},
      {"obstacle_contact_rate", "obstacle_contacts", "obstacle contact rate"},
  };
  return rates;
}

SweepStats compute_sweep_stats(const Sweep& sweep, const std::vector<ResultRow>& rows) {
  const Table t = make_table(sweep, rows);
  const size_t algs = sweep.algorithms.size();
  const size_t points = sweep.num_points();
  const size_t metrics = t.names.size();
  SweepStats s;

  // cells: values[a][p][m], p == points pooled
  std::vector<std::vector<std::vector<std::vector<double>>>> values(
      algs, std::vector<std::vector<std::vector<double>>>(
                points + 1, std::vector<std::vector<double>>(metrics)));
  for (const auto& row : t.rows) {
    for (size_t m = 0; m < metrics; ++m) {
      if (!row.values[m]) continue;
      values[row.algorithm][row.point][m].push_back(*row.values[m]);
      if (points > 1) values[row.algorithm][points][m].push_back(*row.values[m]);
    }
  }
  s.cells.assign(algs, std::vector<std::vector<CellEstimate>>(points + 1));
  for (size_t a = 0; a < algs; ++a) {
    for (size_t p = 0; p <= points; ++p) {
      if (p == points && points == 1) {
        s.cells[a][p] = s.cells[a][0];  // one point: pooled is that point
        continue;
      }
      for (size_t m = 0; m < metrics; ++m) {
        const uint64_t seed =
            derive_seed(derive_seed(sweep.seed ^ kCellSalt, a * (points + 1) + p), m);
        s.cells[a][p].push_back(estimate(t.names[m], m < t.num_rates, values[a][p][m], seed));
      }
    }
  }

  // paired differences against algorithm 0, by replicate
  const size_t reps = sweep.num_replicates();
  std::vector<std::vector<const Table::Row*>> by_rep(reps, std::vector<const Table::Row*>(algs));
  for (const auto& row : t.rows) by_rep[row.replicate][row.algorithm] = &row;
  s.paired.assign(algs > 0 ? algs - 1 : 0, std::vector<std::vector<PairedEstimate>>(points + 1));
  for (size_t b = 1; b < algs; ++b) {
    std::vector<std::vector<std::vector<double>>> diffs(points + 1,
                                                        std::vector<std::vector<double>>(metrics));
    std::vector<std::vector<size_t>> only_b(points + 1, std::vector<size_t>(metrics, 0));
    std::vector<std::vector<size_t>> only_ref(points + 1, std::vector<size_t>(metrics, 0));
    for (size_t r = 0; r < reps; ++r) {
      const Table::Row* ref = by_rep[r][0];
      const Table::Row* alt = by_rep[r][b];
      if (!ref || !alt) continue;
      for (size_t m = 0; m < metrics; ++m) {
        if (!ref->values[m] || !alt->values[m]) continue;
        const double d = *alt->values[m] - *ref->values[m];
        for (size_t p : {ref->point, points}) {
          if (p == points && points == 1) continue;
          diffs[p][m].push_back(d);
          if (m < t.num_rates) {
            only_b[p][m] += d > 0.5 ? 1 : 0;
            only_ref[p][m] += d < -0.5 ? 1 : 0;
          }
        }
      }
    }
    for (size_t p = 0; p <= points; ++p) {
      if (p == points && points == 1) {
        s.paired[b - 1][p] = s.paired[b - 1][0];
        continue;
      }
      for (size_t m = 0; m < metrics; ++m) {
        PairedEstimate e;
        e.metric = t.names[m];
        const MeanEstimate me = bootstrap_mean(
            diffs[p][m], derive_seed(derive_seed(sweep.seed ^ kPairSalt, b * (points + 1) + p), m));
        e.pairs = me.n;
        e.mean_diff = me.mean;
        e.lo = me.lo;
        e.hi = me.hi;
        e.only_algorithm = only_b[p][m];
        e.only_reference = only_ref[p][m];
        s.paired[b - 1][p].push_back(e);
      }
    }
  }
  return s;
}

void write_sweep_report(const std::filesystem::path& dir, const Sweep& sweep,
                        const std::vector<ResultRow>& rows, const Shard& shard) {
  const SweepStats s = compute_sweep_stats(sweep, rows);
  const Table t = make_table(sweep, rows);
  const size_t algs = sweep.algorithms.size();
  const size_t points = sweep.num_points();
  const auto alg_name = [&](size_t a) {
    return std::string(controller::algorithm_name(sweep.algorithms[a]));
  };
  const auto point_name = [&](size_t p) {
    return p == points ? std::string("all") : fmt::format("{}", p);
  };

  // stats.csv and paired.csv: every metric, machine-readable
  std::string stats = "algorithm,point_id,metric,kind,n,estimate,lo,hi\n";
  for (size_t a = 0; a < algs; ++a) {
    for (size_t p = 0; p <= points; ++p) {
      if (p == points && points == 1) continue;
      for (const auto& e : s.cells[a][p]) {
        stats += fmt::format("{},{},{},{},{},{},{},{}\n", alg_name(a), point_name(p), e.metric,
                             e.is_rate ? "rate_wilson" : "mean_bootstrap", e.n,
                             shortest(e.estimate), shortest(e.lo), shortest(e.hi));
      }
    }
  }
  io::write_file_atomic(dir / "stats.csv", stats, io::Durability::kSynced);
  std::string paired =
      "algorithm,reference,point_id,metric,pairs,mean_diff,lo,hi,only_algorithm,only_reference\n";
  for (size_t b = 1; b < algs; ++b) {
    for (size_t p = 0; p <= points; ++p) {
      if (p == points && points == 1) continue;
      for (const auto& e : s.paired[b - 1][p]) {
        paired += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", alg_name(b), alg_name(0),
                              point_name(p), e.metric, e.pairs, shortest(e.mean_diff),
                              shortest(e.lo), shortest(e.hi), e.only_algorithm, e.only_reference);
      }
    }
  }
  io::write_file_atomic(dir / "paired.csv", paired, io::Durability::kSynced);

  // report.md
  std::string md = fmt::format("# Sweep report: {}\n\n", sweep.name);
  std::string alg_list;
  for (size_t a = 0; a < algs; ++a) alg_list += fmt::format("{}{}", a ? ", " : "", alg_name(a));
  md += fmt::format(
      "{} runs: {} grid point(s) x {} run(s) per point x {} algorithm(s) ({}); sweep seed {}; "
      "hribench {}. The base scenario is `{}`; `sweep.expanded.yaml` has every value.\n\n",
      sweep.num_runs(), points, sweep.runs_per_point, algs, alg_list, sweep.seed, core::kVersion,
      sweep.scenario.name);
  if (!shard.whole() || rows.size() != sweep.num_runs()) {
    md += fmt::format(
        "**Partial: shard {}/{}, {} of the sweep's {} runs.** `hribench merge` combines the "
        "shards into the full report.\n\n",
        shard.index, shard.count, rows.size(), sweep.num_runs());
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

  if (!sweep.vary.empty()) {
    md += "## What varies\n\n| path | how |\n|---|---|\n";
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
  }
  if (points > 1) {
    md += "## Grid points\n\n| point |";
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
  }

  md +=
      "## Key metrics by algorithm and grid point\n\nEstimate [95% interval].\n\n"
      "| point | algorithm | n |";
  for (const auto& km : kTableMetrics) md += fmt::format(" {} |", km.label);
  md += "\n|---|---|---|";
  for (size_t i = 0; i < std::size(kTableMetrics); ++i) md += "---|";
  md += "\n";
  for (size_t p = 0; p <= points; ++p) {
    if (p == points && points == 1) continue;
    for (size_t a = 0; a < algs; ++a) {
      const auto& cells = s.cells[a][p];
      md += fmt::format("| {} | {} | {} |", point_name(p), alg_name(a),
                        cells[t.index("contact_rate")].n);
      for (const auto& km : kTableMetrics)
        md += fmt::format(" {} |", cell_text(cells[t.index(km.name)]));
      md += "\n";
    }
  }
  md += "\n";

  for (size_t b = 1; b < algs; ++b) {
    md += fmt::format(
        "## Paired differences: {} - {}\n\nMean over replicates of ({} - {}) [95% bootstrap "
        "interval]; **bold** when the interval excludes 0. For rates, (x:y) counts the "
        "replicates where only {} (x) or only {} (y) had the event.\n\n| point | pairs |",
        alg_name(b), alg_name(0), alg_name(b), alg_name(0), alg_name(b), alg_name(0));
    for (const auto& km : kTableMetrics) md += fmt::format(" {} |", km.label);
    md += "\n|---|---|";
    for (size_t i = 0; i < std::size(kTableMetrics); ++i) md += "---|";
    md += "\n";
    for (size_t p = 0; p <= points; ++p) {
      if (p == points && points == 1) continue;
      const auto& pe = s.paired[b - 1][p];
      md += fmt::format("| {} | {} |", point_name(p), pe[t.index("contact_rate")].pairs);
      for (const auto& km : kTableMetrics) {
        const size_t m = t.index(km.name);
        md += fmt::format(" {} |", paired_text(pe[m], m < t.num_rates));
      }
      md += "\n";
    }
    md += "\n";
  }

  // every metric, one table per algorithm: the numbers of stats.csv, for reading
  md +=
      "## Every metric\n\nMean [95% bootstrap interval] per grid point (rates: Wilson); "
      "docs/metrics.md defines them.\n\n";
  for (size_t a = 0; a < algs; ++a) {
    md += fmt::format("### {}\n\n| metric |", alg_name(a));
    const size_t columns = points == 1 ? 1 : points + 1;
    for (size_t p = 0; p < columns; ++p) {
      md += p == points ? std::string(" all points |") : fmt::format(" point {} |", p);
    }
    md += "\n|---|";
    for (size_t p = 0; p < columns; ++p) md += "---|";
    md += "\n";
    for (size_t m = 0; m < t.names.size(); ++m) {
      md += fmt::format("| `{}` |", t.names[m]);
      for (size_t p = 0; p < columns; ++p) md += fmt::format(" {} |", cell_text(s.cells[a][p][m]));
      md += "\n";
    }
    md += "\n";
  }

  // figures: each key metric against each varied parameter
  std::string figs;
  size_t figure_index = 0;
  for (size_t j = 0; j < sweep.vary.size(); ++j) {
    const Axis axis = axis_for(sweep, j);
    if (!axis.usable) {
      figs += fmt::format("- `{}` is not plotted: {}.\n", sweep.vary[j].path, axis.why_not);
      continue;
    }
    for (size_t f = 0; f < std::size(kFigureMetrics); ++f) {
      const KeyMetric& km = kFigureMetrics[f];
      const std::string stem =
          draw_metric_figure(dir, sweep, t, j, axis, km, kFigureTitles[f], figure_index++);
      figs += fmt::format("![{} against {}]({}.png)\n\n", km.label, sweep.vary[j].path, stem);
    }
  }
  if (!figs.empty()) {
    md +=
        "## Figures\n\nEach point pools every run at that value of the parameter (over the "
        "other parameters); error bars are 95% intervals. The gnuplot scripts and their data "
        "are in figures/ (redraw with `gnuplot NAME.gp` there).\n\n" +
        figs;
  }
  io::write_file_atomic(dir / "report.md", md, io::Durability::kSynced);
}

}  // namespace hribench::sweep
