// The report's figures: each key metric against each varied parameter, as gnuplot scripts
// with their data, drawn to PNG and SVG.
#include "report_figures.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "hribench/io/files.h"
#include "hribench/plot/gnuplot.h"
#include "hribench/plot/style.h"
#include "hribench/sweep/stats.h"

namespace hribench::sweep {
namespace {

/// Salt of the figures' bootstrap streams, so they share none with the statistics' or
/// with the run seeds.
constexpr uint64_t kFigureSalt = 0xf16a'5eed'0000'0003ULL;
/// Bins of a figure against a `uniform` parameter.
constexpr size_t kUniformBins = 5;
/// The most grid values a figure names under its ticks. More do not fit under a 640 px
/// figure even rotated (the league's 24 start points ran into one another): the ticks
/// number them from 1 instead, and the report lists what each number stands for.
constexpr size_t kMaxNamedTicks = 8;

/// A metric plotted against each varied parameter, with its y axis label (with units).
struct FigureMetric {
  const char* name;
  const char* label;
};
constexpr FigureMetric kFigureMetrics[] = {
    {"contact_rate", "contact rate (share of runs with a contact)"},
    {"min_clearance_m", "minimum clearance, rim to body (m)"},
    {"time_unsafe_s", "time inside the safe distance (s)"},
};
/// Figure titles, in kFigureMetrics order.
constexpr const char* kFigureTitles[] = {"contact rate", "minimum clearance",
                                         "time inside the safe distance"};

/// A varied value (an input of the sweep, kept as its text) as a number, when it is one.
std::optional<double> parse_double(const std::string& s) {
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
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

/// A short tick label for a grid value that is not a scalar (a list of faults, a person):
/// the leaf values in order, a map's joined by spaces and a list's items by " + ", and
/// "none" for an empty one, e.g. [{target: "sonar[1]", type: off}] -> "sonar[1] off". The
/// flow YAML that results.csv holds is unreadable under a tick, and its quotes would end
/// gnuplot's label string.
std::string tick_label(const YAML::Node& node) {
  if (node.IsScalar()) {
    std::string out = node.Scalar();
    out.erase(std::remove(out.begin(), out.end(), '"'), out.end());
    return out;
  }
  std::string out;
  const char* sep = node.IsSequence() ? " + " : " ";
  for (const auto& item : node) {
    const std::string part = tick_label(node.IsMap() ? item.second : item);
    if (part.empty() || part == "none") continue;
    if (!out.empty()) out += sep;
    out += part;
  }
  return out.empty() ? "none" : out;
}

/// The x positions and labels a figure groups runs by, for vary entry j.
struct Axis {
  bool usable = false;
  bool numeric = true;              ///< x positions are the values themselves.
  std::vector<double> x;            ///< One per group.
  std::vector<std::string> labels;  ///< One per group.
  /// The ticks number the groups from 1 (a grid of more than kMaxNamedTicks values that
  /// are not numbers); `values` says what each number stands for.
  bool indexed = false;
  std::vector<std::string> values;  ///< Each group's value as results.csv holds it, when indexed.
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
      a.labels.push_back(v.grid[g].IsScalar() ? label : tick_label(v.grid[g]));
    }
    if (!a.numeric) {
      for (size_t g = 0; g < a.x.size(); ++g) a.x[g] = static_cast<double>(g);
      a.indexed = v.grid.size() > kMaxNamedTicks;
      if (a.indexed) {
        for (const YAML::Node& value : v.grid) a.values.push_back(value_cell(value));
      }
    }
  } else if (v.kind == VaryKind::kUniform) {
    a.usable = v.hi > v.lo;
    if (!a.usable) a.why_not = "a zero-width range";
    for (size_t b = 0; b < kUniformBins; ++b) {
      const double c = v.lo + (v.hi - v.lo) * (static_cast<double>(b) + 0.5) / kUniformBins;
      a.x.push_back(c);
      a.labels.push_back(shortest_cell(c));
    }
  } else {
    a.why_not = "a point drawn in a disc (no single axis)";
  }
  return a;
}

/// The group of a row on axis j, or nullopt.
std::optional<size_t> group_of(const Sweep& sweep, size_t j, const MetricTable::Row& row) {
  const VarySpec& v = sweep.vary[j];
  if (v.kind == VaryKind::kGrid) return sweep.grid_indices(row.point)[j];
  const auto d = parse_double(row.varied[j]);
  if (!d || !(v.hi > v.lo)) return std::nullopt;
  const double f = (*d - v.lo) / (v.hi - v.lo);
  return std::min(kUniformBins - 1, static_cast<size_t>(std::max(0.0, f) * kUniformBins));
}

/// Draws one figure: metric m against vary entry j, one line per algorithm; returns the
/// file stem (relative to DIR) when drawn or kept.
std::string draw_metric_figure(const std::filesystem::path& dir, const Sweep& sweep,
                               const MetricTable& t, size_t j, const Axis& axis,
                               const FigureMetric& km, const char* title, size_t figure_index) {
  const size_t m = t.index(km.name);
  const bool is_rate = m < t.num_rates;
  const size_t algs = sweep.study.algorithms.size();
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
    const std::string n = controller::algorithm_name(sweep.study.algorithms[a]);
    data += fmt::format("\t{0}_estimate\t{0}_lo\t{0}_hi\t{0}_n", n);
  }
  data += "\n";
  for (size_t g = 0; g < groups; ++g) {
    data += fmt::format("{}\t\"{}\"", shortest_cell(axis.x[g]), axis.labels[g]);
    for (size_t a = 0; a < algs; ++a) {
      const CellEstimate e = estimate_cell(
          km.name, is_rate, values[a][g],
          derive_seed(sweep.study.seed ^ kFigureSalt, figure_index * 1'000'003 + a * groups + g));
      if (e.n == 0) {
        data += "\tNaN\tNaN\tNaN\t0";
      } else {
        data += fmt::format("\t{}\t{}\t{}\t{}", shortest_cell(e.estimate), shortest_cell(e.lo),
                            shortest_cell(e.hi), e.n);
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
  body += fmt::format("set title \"{}: {}\\n(error bars: 95% {} interval)\"\n", sweep.study.name,
                      title, is_rate ? "Wilson" : "bootstrap");
  body += fmt::format("set xlabel \"{}{}{}\"\n", v.path, unit_of(v.path),
                      v.kind == VaryKind::kUniform
                          ? fmt::format(", drawn uniformly; {} bins", kUniformBins)
                      : axis.indexed ? ": grid value number (report.md lists them)"
                                     : "");
  body += fmt::format("set ylabel \"{}\"\n", km.label);
  // a row of space between the x label and the key, which sat on it with five series
  body +=
      "set key below horizontal maxcols 3 height 1.5 font ',10'\nset grid\nset datafile missing "
      "'NaN'\n";
  body += "set datafile separator '\\t'\n";
  if (is_rate) body += "set yrange [-0.05:1.05]\n";
  const double lo = axis.x.front(), hi = axis.x.back();
  const double pad = groups > 1 ? 0.08 * std::abs(hi - lo) : 0.5;
  body += fmt::format("set xrange [{}:{}]\n", shortest_cell(std::min(lo, hi) - pad),
                      shortest_cell(std::max(lo, hi) + pad));
  body += "set offsets 0, 0, graph 0.05, graph 0.05\n";
  if (axis.indexed) {
    body += "set xtics (";
    for (size_t g = 0; g < groups; ++g) {
      body += fmt::format("{}\"{}\" {}", g ? ", " : "", g + 1, shortest_cell(axis.x[g]));
    }
    body += ")\n";
  } else if (!axis.numeric) {
    // the ticks once, at the groups' centres: one xtic() per series drew every label once
    // per algorithm, each at its series' offset
    body += "set xtics (";
    for (size_t g = 0; g < groups; ++g) {
      std::string label = axis.labels[g];
      label.erase(std::remove(label.begin(), label.end(), '"'), label.end());
      body += fmt::format("{}\"{}\" {}", g ? ", " : "", label, shortest_cell(axis.x[g]));
    }
    body += ") rotate by -20\n";
  }
  body += "plot ";
  for (size_t a = 0; a < algs; ++a) {
    const size_t c = 3 + 4 * a;
    const double off = (static_cast<double>(a) - 0.5 * static_cast<double>(algs - 1)) * dx;
    // gnuplot's own colours for the first four series; its fifth is a pale yellow that a
    // reader barely sees on white and takes for the fourth's orange, so the fifth and
    // later take dark hues of the house palette
    const char* kLaterColours[] = {plot::style::kRed, plot::style::kBrown, plot::style::kPink,
                                   plot::style::kGrey, plot::style::kCyan};
    const std::string colour = a < 4 ? "" : fmt::format(" lc rgb '{}'", kLaterColours[(a - 4) % 5]);
    body += fmt::format(
        "{}'{}.dat' using ($1{:+}):{}:{}:{} with yerrorlines lw 2{} pt {} ps 1.2 "
        "title '{}'",
        a ? ", \\\n     " : "", stem, off, c, c + 1, c + 2, colour, 7 + 2 * static_cast<int>(a),
        controller::algorithm_name(sweep.study.algorithms[a]));
  }
  body += "\n";
  plot::draw_figure(fig_dir / stem, body);
  return "figures/" + stem;
}

}  // namespace

std::vector<ReportFigure> draw_sweep_figures(const std::filesystem::path& dir, const Sweep& sweep,
                                             const MetricTable& t) {
  std::vector<ReportFigure> figures;
  size_t figure_index = 0;
  for (size_t j = 0; j < sweep.vary.size(); ++j) {
    const Axis axis = axis_for(sweep, j);
    if (!axis.usable) {
      figures.push_back({sweep.vary[j].path, "", "", axis.why_not, {}});
      continue;
    }
    for (size_t f = 0; f < std::size(kFigureMetrics); ++f) {
      const FigureMetric& km = kFigureMetrics[f];
      const std::string stem =
          draw_metric_figure(dir, sweep, t, j, axis, km, kFigureTitles[f], figure_index++);
      figures.push_back({sweep.vary[j].path, stem, km.label, "", axis.values});
    }
  }
  return figures;
}

}  // namespace hribench::sweep
