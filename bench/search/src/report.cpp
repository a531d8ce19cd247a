// A finished search's outputs: progress, worst cases, report.md.
#include "hribench/search/report.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "hribench/core/run_dir.h"
#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/core/strict_yaml.h"
#include "hribench/io/files.h"
#include "hribench/plot/gnuplot.h"
#include "hribench/plot/style.h"
#include "hribench/sweep/results.h"

namespace hribench::search {
namespace {

constexpr const char* kColours[] = {plot::style::kBlue,   plot::style::kRed,   plot::style::kGreen,
                                    plot::style::kPurple, plot::style::kBrown, plot::style::kPink};

std::string cell(const std::optional<double>& v) {
  return v ? core::format_number(*v) : "";
}

std::string shown(const std::optional<double>& v) {
  return v ? fmt::format("{:.4g}", *v) : "null";
}

/// The worst objective among cases[0, n) that are done.
std::optional<double> worst_prefix(const Search& s, const std::vector<Case>& cases, size_t n) {
  std::optional<double> w;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n && i < cases.size(); ++i) {
    const double sc = score(s, cases[i].objective);
    if (sc < best) {
      best = sc;
      w = cases[i].objective;
    }
  }
  return w;
}

std::string worst_name(const Search& s, controller::AlgorithmId a) {
  const std::string n = fmt::format("{}-worst-{}", s.study.name, controller::algorithm_name(a));
  return core::is_valid_name(n) ? n : fmt::format("worst-{}", controller::algorithm_name(a));
}

core::Scenario worst_scenario(const Search& s, const AlgorithmSearch& as) {
  core::Scenario sc = worst_case(s, as).scenario;
  sc.robot.algorithm = as.algorithm;
  sc.name = worst_name(s, as.algorithm);
  return sc;
}

/// The first run (1-based) at which the CEM reached its final worst.
size_t runs_to_worst(const Search& s, const AlgorithmSearch& as) {
  const double target = score(s, as.cem[as.worst_cem].objective);
  for (size_t i = 0; i < as.cem.size(); ++i) {
    if (score(s, as.cem[i].objective) <= target) return i + 1;
  }
  return as.cem.size();
}

std::string bound_text(const Bound& b) {
  if (b.kind == BoundKind::kRange) return fmt::format("range [{}, {}]", b.lo, b.hi);
  return fmt::format("polar: centre [{}, {}], distance [{}, {}] m, bearing [{}, {}] deg",
                     b.center_x, b.center_y, b.distance_lo_m, b.distance_hi_m, b.bearing_lo_deg,
                     b.bearing_hi_deg);
}

plot::FigureFiles draw_progress(const std::filesystem::path& dir, const Search& s) {
  std::string body =
      "set datafile separator ','\nset datafile missing ''\n"
      "set key below horizontal noenhanced\nset grid\n"
      "set xlabel 'runs (per algorithm and method)'\n";
  body += fmt::format("set ylabel '{} ({})' noenhanced\n", s.objective.metric,
                      s.objective.maximize ? "maximised" : "minimised");
  body += fmt::format("set title 'search {}: worst case found so far' noenhanced\n", s.study.name);
  body += "plot ";
  for (size_t a = 0; a < s.study.algorithms.size(); ++a) {
    const std::string alg(controller::algorithm_name(s.study.algorithms[a]));
    const char* colour = kColours[a % std::size(kColours)];
    const size_t cem_col = 3 + 2 * a;
    if (a > 0) body += ", \\\n     ";
    body += fmt::format(
        "'progress.csv' using 2:{} with linespoints lw 2 pt 7 ps 0.6 lc rgb '{}' title '{} CEM'",
        cem_col, colour, alg);
    if (s.random_baseline) {
      body += fmt::format(
          ", \\\n     'progress.csv' using 2:{} with lines lw 2 dt 2 lc rgb '{}' title '{} random'",
          cem_col + 1, colour, alg);
    }
  }
  body += "\n";
  return plot::draw_figure(dir / "progress", body, plot::FigureSize{640, 420, 11});
}

std::string report_md(const Search& s, const SearchOutcome& outcome,
                      const std::vector<WorstCase>& worst) {
  std::string md = fmt::format("# Search {}\n\n", s.study.name);
  md += fmt::format(
      "Objective: **{} {}**. Base scenario: {}. Seed {}; budget {} runs per algorithm for the "
      "cross-entropy method (CEM: {} iteration{} of {} cases, elite fraction {}, smoothing {}, "
      "least spread {} of each bound){}. Every run uses the base scenario's seed ({}). "
      "Implausible cases were never proposed: a person faster than {} m/s, a path leg "
      "through an obstacle, a start overlapping the robot, or a point outside the room "
      "[{}, {}] x [{}, {}] m.\n\n",
      s.objective.maximize ? "maximize" : "minimize", s.objective.metric,
      s.study.base.empty() ? "inline" : "`" + s.study.base + "`", s.study.seed, s.budget,
      s.iterations(), s.iterations() == 1 ? "" : "s", s.population, s.elite_fraction, s.smoothing,
      s.min_sd, s.random_baseline ? "; beside it a random search with the same budget" : "",
      s.study.scenario.seed, s.max_person_speed_mps, s.room.min.x(), s.room.max.x(), s.room.min.y(),
      s.room.max.y());
  md += "| varied | bounds |\n|---|---|\n";
  for (const auto& b : s.vary) md += fmt::format("| `{}` | {} |\n", b.path, bound_text(b));
  md += "\n## The worst case per algorithm\n\n";
  md += fmt::format("| algorithm | CEM worst {} | at run | random search worst |",
                    s.objective.metric);
  md += " random cases as bad | P(random search of the budget finds as bad) |\n";
  md += "|---|--:|--:|--:|--:|--:|\n";
  for (const auto& as : outcome.algorithms) {
    const std::optional<double> w = as.cem[as.worst_cem].objective;
    md += fmt::format("| {} | {} | {} | ", controller::algorithm_name(as.algorithm), shown(w),
                      runs_to_worst(s, as));
    if (as.random.empty()) {
      md += "- | - | - |\n";
      continue;
    }
    const double target = score(s, w);
    size_t k = 0;
    for (const auto& c : as.random) k += score(s, c.objective) <= target ? 1 : 0;
    const double n = static_cast<double>(as.random.size());
    const double p = 1.0 - std::pow(1.0 - static_cast<double>(k) / n, n);
    md += fmt::format("{} | {} of {} | {} |\n", shown(as.random[as.worst_random].objective), k,
                      as.random.size(),
                      k == 0 ? fmt::format("below 1 - (1 - 3/{0})^{0} = {1:.2f} (none of {0})",
                                           as.random.size(), 1.0 - std::pow(1.0 - 3.0 / n, n))
                             : fmt::format("{:.2f}", p));
  }
  md +=
      "\n\"random cases as bad\" counts the random search's cases at least as bad as the CEM's "
      "worst; a random search of the same budget draws such a case with probability "
      "1 - (1 - k/N)^N (with k = 0 the rule of three bounds k/N by 3/N at 95 %).\n";

  for (const auto& wc : worst) {
    if (wc.label == "worst") continue;
    md += fmt::format("\n### {}\n\n", wc.label);
    const AlgorithmSearch* as = nullptr;
    for (const auto& x : outcome.algorithms) {
      if (controller::algorithm_name(x.algorithm) == wc.label) as = &x;
    }
    const Case& c = worst_case(s, *as);
    md += fmt::format("Found by the {}. Scenario: [`{}`]({}), run directory [`{}/`]({}/).\n\n",
                      wc.by_random ? "random search" : "CEM", wc.yaml.filename().string(),
                      wc.yaml.filename().string(), wc.run_dir.filename().string(),
                      wc.run_dir.filename().string());
    md += "| varied | value |\n|---|---|\n";
    const auto cols = value_columns(s);
    for (size_t j = 0; j < cols.size(); ++j) {
      md += fmt::format("| `{}` | {} |\n", cols[j], c.cells[j]);
    }
    md += "\n| metric | value |\n|---|--:|\n";
    const nlohmann::ordered_json summary = core::summary_json(wc.run);
    for (const auto& [key, value] : summary.items()) {
      if (value.is_number()) md += fmt::format("| {} | {} |\n", key, value.dump());
      if (value.is_null()) md += fmt::format("| {} | null |\n", key);
    }
    const std::string d = wc.run_dir.filename().string();
    md += fmt::format("\n![paths]({0}/paths.png) ![clearance]({0}/clearance.png)\n", d);
  }
  md +=
      "\n## Progress\n\n![progress](progress.png)\n\n`progress.csv` holds the worst objective "
      "so far per CEM iteration, and the random search's after as many runs.\n";
  return md;
}

}  // namespace

const Case& worst_case(const Search& s, const AlgorithmSearch& as, bool* by_random) {
  const Case& cem = as.cem[as.worst_cem];
  const bool random = !as.random.empty() &&
                      score(s, as.random[as.worst_random].objective) < score(s, cem.objective);
  if (by_random != nullptr) *by_random = random;
  return random ? as.random[as.worst_random] : cem;
}

std::string progress_csv(const Search& s, const SearchOutcome& outcome) {
  std::string text = "iteration,runs";
  for (const auto a : s.study.algorithms) {
    const std::string n(controller::algorithm_name(a));
    text += fmt::format(",cem_{0},random_{0}", n);
  }
  text += "\n";
  for (size_t k = 0; k < s.iterations(); ++k) {
    const size_t runs = std::min(s.budget, (k + 1) * s.population);
    text += fmt::format("{},{}", k, runs);
    for (const auto& as : outcome.algorithms) {
      // appended in pieces: `"," + string` trips a false -Wrestrict in GCC 12
      text += ',';
      text += cell(worst_prefix(s, as.cem, runs));
      text += ',';
      if (!as.random.empty()) text += cell(worst_prefix(s, as.random, runs));
    }
    text += "\n";
  }
  return text;
}

std::string worst_yaml_text(const Search& s, const AlgorithmSearch& as) {
  bool by_random = false;
  const Case& c = worst_case(s, as, &by_random);
  const core::Scenario sc = worst_scenario(s, as);
  std::string head = fmt::format(
      "# The worst case `hribench search` found for {} in search '{}' ({}, seed {}, budget {}):\n"
      "# {} = {}, by the {}. Run it as is: hribench run THIS_FILE\n",
      controller::algorithm_name(as.algorithm), s.study.name, s.source, s.study.seed, s.budget,
      s.objective.metric, cell(c.objective), by_random ? "random search" : "cross-entropy method");
  const auto cols = value_columns(s);
  head += "# varied:";
  for (size_t j = 0; j < cols.size(); ++j) head += fmt::format(" {} = {};", cols[j], c.cells[j]);
  head.back() = '\n';
  return head + core::scenario_to_yaml_text(sc);
}

std::vector<WorstCase> write_search_outputs(const std::filesystem::path& dir, const Search& s,
                                            const SearchOutcome& outcome) {
  std::vector<WorstCase> out;
  size_t worst_alg = 0;
  double worst_score = std::numeric_limits<double>::infinity();
  for (size_t a = 0; a < outcome.algorithms.size(); ++a) {
    const AlgorithmSearch& as = outcome.algorithms[a];
    WorstCase wc;
    wc.label = std::string(controller::algorithm_name(as.algorithm));
    const Case& c = worst_case(s, as, &wc.by_random);
    wc.scenario = worst_scenario(s, as);
    wc.yaml = dir / fmt::format("worst-{}.yaml", wc.label);
    wc.run_dir = dir / fmt::format("worst-{}", wc.label);
    wc.run = core::run_native(wc.scenario, /*trace=*/true);
    sweep::ResultRow row;
    row.summary = wc.run.summary;
    row.safe_distance_m = wc.run.safe_distance_m;
    const auto again = sweep::result_metric_value(row, s.objective.metric_index);
    if (again != c.objective) {
      throw std::logic_error(fmt::format("the worst case of {} ran again gives {} = {}, not {}",
                                         wc.label, s.objective.metric, cell(again),
                                         cell(c.objective)));
    }
    if (score(s, c.objective) < worst_score || a == 0) {
      worst_score = score(s, c.objective);
      worst_alg = a;
    }
    io::write_file_atomic(wc.yaml, worst_yaml_text(s, as));
    core::write_run_dir(wc.run_dir, wc.run);
    out.push_back(std::move(wc));
  }
  WorstCase all = out[worst_alg];
  all.label = "worst";
  all.yaml = dir / "worst.yaml";
  all.run_dir = dir / "worst";
  io::write_file_atomic(all.yaml, worst_yaml_text(s, outcome.algorithms[worst_alg]));
  core::write_run_dir(all.run_dir, all.run);
  out.push_back(std::move(all));

  io::write_file_atomic(dir / "progress.csv", progress_csv(s, outcome));
  draw_progress(dir, s);
  io::write_file_atomic(dir / "report.md", report_md(s, outcome, out));
  return out;
}

}  // namespace hribench::search
