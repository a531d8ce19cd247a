// Search execution: proposals, a pool of workers per batch, the runs file and resume.
#include "hribench/search/runner.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "hribench/core/runner.h"
#include "hribench/core/strict_yaml.h"
#include "hribench/io/append_file.h"
#include "hribench/io/files.h"
#include "hribench/search/cem.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/resume_dir.h"
#include "hribench/sweep/stats.h"

namespace hribench::search {
namespace {

using Clock = std::chrono::steady_clock;

/// Salts of the proposal streams: the CEM's and the random search's never coincide.
constexpr uint64_t kCemSalt = 0xce11'5ea4'c4ed'0001ULL;
constexpr uint64_t kRandomSalt = 0x4a4d'0b5e'a4c4'0002ULL;

constexpr const char* kMethodNames[] = {"cem", "random"};

int resolve_jobs(int jobs) {
  if (jobs > 0) return jobs;
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

/// run_id = (algorithm * 2 + method) * budget + index (method 0 the CEM, 1 the random search).
size_t run_id_of(const Search& s, size_t algorithm, int method, size_t index) {
  return (algorithm * 2 + static_cast<size_t>(method)) * s.budget + index;
}

/// A row of runs.csv read back.
struct KnownRow {
  std::vector<std::string> cells;
  std::optional<double> objective;
  int line = 0;
};

std::string objective_cell(const std::optional<double>& v) {
  return v ? core::format_number(*v) : "";
}

std::string header_line(const Search& s) {
  std::string h = "run_id,algorithm,method,iteration,objective";
  for (const auto& c : value_columns(s)) h += "," + c;
  return h + "\n";
}

std::string row_line(const Search& s, size_t algorithm, int method, size_t index, const Case& c) {
  std::string line =
      fmt::format("{},{},{},{},{}", run_id_of(s, algorithm, method, index),
                  controller::algorithm_name(s.study.algorithms[algorithm]), kMethodNames[method],
                  index / s.population, objective_cell(c.objective));
  for (const auto& cell : c.cells) line += "," + cell;
  return line + "\n";
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

/// Parses runs.csv text; the rows by run_id. A torn last line is left out (good_bytes ends
/// before it); any other bad line throws.
std::map<size_t, KnownRow> parse_runs(std::string_view text, const std::string& file,
                                      const Search& s, size_t* good_bytes, bool* torn) {
  std::map<size_t, KnownRow> rows;
  const std::string header = header_line(s);
  *torn = false;
  *good_bytes = 0;
  if (text.size() < header.size() || text.substr(0, header.size()) != header) {
    if (header.compare(0, text.size(), text) == 0) {  // a torn header: start again
      *torn = !text.empty();
      return rows;
    }
    throw sweep::ResultsError(file, 1, "the header is not this search's");
  }
  size_t pos = header.size();
  *good_bytes = pos;
  const size_t columns = 5 + value_columns(s).size();
  for (int line_no = 2; pos < text.size(); ++line_no) {
    const size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) {
      *torn = true;
      break;
    }
    const std::string_view line = text.substr(pos, nl - pos);
    const auto fields = split(line);
    const auto bad = [&](const std::string& why) { throw sweep::ResultsError(file, line_no, why); };
    if (fields.size() != columns) bad(fmt::format("{} cells, expected {}", fields.size(), columns));
    size_t id = 0;
    const auto [e, ec] = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), id);
    if (ec != std::errc() || e != fields[0].data() + fields[0].size()) bad("bad run_id");
    const size_t per_method = s.budget;
    const size_t algorithm = id / (2 * per_method);
    const int method = static_cast<int>((id / per_method) % 2);
    const size_t index = id % per_method;
    if (algorithm >= s.study.algorithms.size() || (method == 1 && !s.random_baseline)) {
      bad(fmt::format("run {} is not a run of this search", id));
    }
    if (fields[1] != controller::algorithm_name(s.study.algorithms[algorithm]) ||
        fields[2] != kMethodNames[method] || fields[3] != fmt::format("{}", index / s.population)) {
      bad(fmt::format("run {}: algorithm, method or iteration disagree with the run layout", id));
    }
    KnownRow row;
    row.line = line_no;
    if (!fields[4].empty()) {
      double v = 0.0;
      const char* b = fields[4].data();
      const auto [end, ec2] = std::from_chars(b, b + fields[4].size(), v);
      if (ec2 != std::errc() || end != b + fields[4].size() ||
          core::format_number(v) != fields[4]) {
        bad(fmt::format("run {}: objective '{}' is not a number as this command writes it", id,
                        fields[4]));
      }
      row.objective = v;
    }
    for (size_t k = 5; k < fields.size(); ++k) row.cells.emplace_back(fields[k]);
    if (!rows.emplace(id, std::move(row)).second) bad(fmt::format("run {} appears twice", id));
    pos = nl + 1;
    *good_bytes = pos;
  }
  return rows;
}

/// Draws a plausible case from `draw` (rejection, at most kMaxTries draws); after that
/// many the case is `fallback` again (the worst so far), or the search fails.
Case propose(const Search& s, const std::function<UnitPoint()>& draw, const Case* fallback) {
  std::string last;
  for (int t = 0; t < kMaxTries; ++t) {
    UnitPoint u = draw();
    Candidate c = make_candidate(s, u);
    if (c.scenario) {
      Case out;
      out.cells = value_cells(s, u);
      out.u = std::move(u);
      out.scenario = std::move(*c.scenario);
      return out;
    }
    last = c.why;
  }
  if (fallback != nullptr) {
    Case out = *fallback;
    out.done = false;
    out.objective.reset();
    return out;
  }
  throw std::runtime_error(
      fmt::format("{}: no plausible case in {} draws; the last: {}", s.source, kMaxTries, last));
}

/// The index of the worst case among `cases[first, end)` that are done; `first` when none.
size_t worst_of(const Search& s, const std::vector<Case>& cases, size_t first, size_t end) {
  size_t best = first;
  double best_score = std::numeric_limits<double>::infinity();
  bool any = false;
  for (size_t i = first; i < end; ++i) {
    if (!cases[i].done) continue;
    const double sc = score(s, cases[i].objective);
    if (!any || sc < best_score) {
      best = i;
      best_score = sc;
      any = true;
    }
  }
  return best;
}

/// Shared by run_search and run_search_in_memory: proposes, fills in what is known, runs
/// the rest, and reports each finished run to `on_done` (under a lock).
class Engine {
 public:
  using OnDone = std::function<void(size_t algorithm, int method, size_t index, const Case&)>;

  Engine(const Search& s, int jobs, const std::atomic<bool>* stop, size_t stop_after,
         std::map<size_t, KnownRow> known, std::string known_file, OnDone on_done,
         std::function<void()> on_batch, bool progress)
      : s_(s),
        jobs_(jobs),
        stop_(stop),
        stop_after_(stop_after),
        known_(std::move(known)),
        known_file_(std::move(known_file)),
        on_done_(std::move(on_done)),
        on_batch_(std::move(on_batch)),
        progress_(progress) {}

  /// Runs everything; returns whether it completed.
  bool run(SearchOutcome& out) {
    std::vector<bool> periodic;
    for (const auto& b : s_.vary) {
      for (size_t k = 0; k < b.dims(); ++k) periodic.push_back(b.periodic(k));
    }
    for (size_t a = 0; a < s_.study.algorithms.size(); ++a) {
      out.algorithms.emplace_back();
      AlgorithmSearch& as = out.algorithms.back();
      as.algorithm = s_.study.algorithms[a];
      if (s_.random_baseline) {
        for (size_t i = 0; i < s_.budget; ++i) {
          sweep::SplitMix64 rng(sweep::derive_seed(s_.study.seed ^ kRandomSalt, i));
          const auto draw = [&] {
            UnitPoint u(periodic.size());
            for (double& x : u) x = rng.uniform01();
            return u;
          };
          as.random.push_back(propose(s_, draw, nullptr));
        }
        if (!settle(a, 1, as.random, 0)) return false;
        as.worst_random = worst_of(s_, as.random, 0, as.random.size());
      }
      Distribution dist(periodic);
      for (size_t k = 0; k < s_.iterations(); ++k) {
        const size_t first = k * s_.population;
        const size_t n = std::min(s_.population, s_.budget - first);
        const Case* fallback = first > 0 ? &as.cem[worst_of(s_, as.cem, 0, first)] : nullptr;
        std::vector<Case> batch;
        for (size_t j = 0; j < n; ++j) {
          sweep::SplitMix64 rng(
              sweep::derive_seed(sweep::derive_seed(s_.study.seed ^ kCemSalt, k), j));
          const auto draw = [&] { return dist.sample(rng); };
          batch.push_back(propose(s_, draw, fallback));
        }
        for (auto& c : batch) as.cem.push_back(std::move(c));
        if (!settle(a, 0, as.cem, first)) return false;
        // the elites: the worst ceil(rho n) of the iteration, ties by run order
        std::vector<size_t> order(n);
        for (size_t j = 0; j < n; ++j) order[j] = first + j;
        std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
          return score(s_, as.cem[x].objective) < score(s_, as.cem[y].objective);
        });
        const size_t elites = std::max<size_t>(
            1, static_cast<size_t>(std::ceil(s_.elite_fraction * static_cast<double>(n))));
        std::vector<UnitPoint> elite_points;
        for (size_t j = 0; j < elites; ++j) elite_points.push_back(as.cem[order[j]].u);
        // centred on the worst case so far (see cem.h): the elites of an objective with
        // several modes, such as six blind gaps, average to a point between them
        const size_t w = worst_of(s_, as.cem, 0, as.cem.size());
        dist.refit(elite_points, s_.smoothing, s_.min_sd, &as.cem[w].u);
        if (progress_) {
          std::fprintf(stderr, "%s: iteration %zu/%zu, worst %s = %s\n",
                       std::string(controller::algorithm_name(as.algorithm)).c_str(), k + 1,
                       s_.iterations(), s_.objective.metric.c_str(),
                       objective_cell(as.cem[w].objective).c_str());
        }
      }
      as.worst_cem = worst_of(s_, as.cem, 0, as.cem.size());
    }
    return true;
  }

  size_t ran() const { return ran_; }
  size_t resumed() const { return resumed_; }

 private:
  /// Fills cases[first..] from the known rows, runs the rest; false when stopped.
  bool settle(size_t a, int method, std::vector<Case>& cases, size_t first) {
    std::vector<size_t> todo;
    for (size_t i = first; i < cases.size(); ++i) {
      const size_t id = run_id_of(s_, a, method, i);
      const auto it = known_.find(id);
      if (it == known_.end()) {
        todo.push_back(i);
        continue;
      }
      if (it->second.cells != cases[i].cells) {
        throw sweep::ResultsError(known_file_, it->second.line,
                                  fmt::format("run {} holds other values than this search draws "
                                              "for it; choose another --out",
                                              id));
      }
      cases[i].objective = it->second.objective;
      cases[i].done = true;
      ++resumed_;
    }
    if (todo.empty()) return true;
    std::atomic<size_t> next{0};
    std::mutex mutex;
    std::exception_ptr error;
    std::atomic<bool> failed{false};
    const auto stopping = [&] {
      return (stop_ && stop_->load()) || failed.load() ||
             (stop_after_ > 0 && ran_started_.load() >= stop_after_);
    };
    const auto work = [&] {
      try {
        while (!stopping()) {
          const size_t t = next.fetch_add(1);
          if (t >= todo.size()) break;
          ++ran_started_;
          Case& c = cases[todo[t]];
          core::Scenario sc = c.scenario;
          sc.robot.algorithm = s_.study.algorithms[a];
          const core::RunOutput run = core::run_native(sc, /*trace=*/false);
          sweep::ResultRow row;
          row.summary = run.summary;
          row.safe_distance_m = run.safe_distance_m;
          const std::optional<double> v =
              sweep::result_metric_value(row, s_.objective.metric_index);
          std::lock_guard lock(mutex);
          c.objective = v;
          c.done = true;
          ++ran_;
          on_done_(a, method, todo[t], c);
        }
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    };
    const int jobs = std::min<int>(jobs_, static_cast<int>(todo.size()));
    std::vector<std::thread> workers;
    for (int j = 1; j < jobs; ++j) workers.emplace_back(work);
    work();
    for (auto& w : workers) w.join();
    if (on_batch_) on_batch_();
    if (error) std::rethrow_exception(error);
    return std::all_of(cases.begin() + static_cast<std::ptrdiff_t>(first), cases.end(),
                       [](const Case& c) { return c.done; });
  }

  const Search& s_;
  int jobs_;
  const std::atomic<bool>* stop_;
  size_t stop_after_;
  std::map<size_t, KnownRow> known_;
  std::string known_file_;
  OnDone on_done_;
  std::function<void()> on_batch_;
  bool progress_;
  size_t ran_ = 0;
  size_t resumed_ = 0;
  std::atomic<size_t> ran_started_{0};
};

size_t total_runs(const Search& s) {
  return s.study.algorithms.size() * s.budget * (s.random_baseline ? 2 : 1);
}

}  // namespace

double score(const Search& search, const std::optional<double>& objective) {
  if (!objective) return std::numeric_limits<double>::infinity();
  return search.objective.maximize ? -*objective : *objective;
}

SearchOutcome run_search_in_memory(const Search& search, int jobs) {
  SearchOutcome out;
  out.jobs = resolve_jobs(jobs);
  out.total_runs = total_runs(search);
  Engine engine(
      search, out.jobs, nullptr, 0, {}, "", [](size_t, int, size_t, const Case&) {}, nullptr,
      false);
  out.complete = engine.run(out);
  out.ran = engine.ran();
  return out;
}

SearchOutcome run_search(const Search& search, const SearchOptions& options) {
  SearchOutcome out;
  out.jobs = resolve_jobs(options.jobs);
  out.total_runs = total_runs(search);
  const std::filesystem::path& dir = options.out_dir;
  const std::filesystem::path runs = dir / "runs.csv";

  // an existing DIR must hold this very search; its finished rows are kept
  std::map<size_t, KnownRow> known;
  const sweep::ResumeDir resume{
      dir,        "search.expanded.yaml", search_expanded_yaml(search),
      "runs.csv", header_line(search),    "another search or hribench version",
      "search"};
  out.torn_row_dropped = sweep::open_resume_dir(resume, [&](const std::filesystem::path& path) {
    const std::string text = io::read_file(path).value_or("");
    sweep::RowsFileState found;
    // a file without a whole header holds no rows either
    known = parse_runs(text, path.string(), search, &found.good_bytes, &found.torn_tail);
    return found;
  });

  io::AppendFile file(runs);  // synced and closed also when a run throws
  const auto start = Clock::now();
  Engine engine(
      search, out.jobs, options.stop, options.stop_after_runs, known, runs.string(),
      [&](size_t a, int method, size_t index, const Case& c) {
        // one write(2) per complete row: a killed process never leaves half of one
        file.append(row_line(search, a, method, index, c));
      },
      [&] { file.sync(); }, options.progress);
  out.complete = engine.run(out);
  file.close();
  out.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  out.ran = engine.ran();
  out.resumed = engine.resumed();
  if (!out.complete) return out;

  // every run is done: the file in run order, whatever order the threads and resumes left
  std::string text = header_line(search);
  for (size_t a = 0; a < out.algorithms.size(); ++a) {
    const AlgorithmSearch& as = out.algorithms[a];
    for (size_t i = 0; i < as.cem.size(); ++i) text += row_line(search, a, 0, i, as.cem[i]);
    for (size_t i = 0; i < as.random.size(); ++i) text += row_line(search, a, 1, i, as.random[i]);
  }
  io::write_file_atomic(runs, text, io::Durability::kSynced);
  return out;
}

}  // namespace hribench::search
