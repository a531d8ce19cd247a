// Sweep execution: a pool of workers pulling run ids, an append-only results file, resume.
#include "hribench/sweep/runner.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "hribench/core/robot_params.h"
#include "hribench/core/runner.h"
#include "hribench/io/append_file.h"
#include "hribench/io/files.h"
#include "hribench/sweep/report.h"
#include "hribench/sweep/resume_dir.h"

namespace hribench::sweep {
namespace {

using Clock = std::chrono::steady_clock;

int resolve_jobs(int jobs) {
  if (jobs > 0) return jobs;
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

/// Runs of the shard, ascending.
std::vector<size_t> shard_runs(const Sweep& sweep, const Shard& shard) {
  const size_t reps = sweep.num_replicates();
  const size_t algs = sweep.study.algorithms.size();
  std::vector<size_t> ids;
  for (size_t r = shard.first_replicate(reps); r < shard.end_replicate(reps); ++r) {
    for (size_t a = 0; a < algs; ++a) ids.push_back(r * algs + a);
  }
  return ids;
}

std::string format_eta(double s) {
  if (!(s >= 0.0) || s > 1e7) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, (t / 60) % 60, t % 60)
                   : fmt::format("{}:{:02}", t / 60, t % 60);
}

/// Work shared by the workers of one sweep.
class Pool {
 public:
  Pool(const Sweep& sweep, const std::vector<Replicate>& replicates, std::vector<size_t> todo,
       const std::atomic<bool>* stop)
      : sweep_(sweep), replicates_(replicates), todo_(std::move(todo)), stop_(stop) {}

  /// Runs everything on `jobs` threads; `on_row` is called under the pool's lock for each
  /// finished run, `tick` on the calling thread about every 0.2 s with the count done.
  template <typename OnRow, typename Tick>
  void run(int jobs, OnRow on_row, Tick tick) {
    std::vector<std::thread> workers;
    for (int j = 0; j < jobs; ++j) {
      workers.emplace_back([&] { work(on_row); });
    }
    {
      std::unique_lock lock(mutex_);
      while (finished_workers_ < jobs) {
        cv_.wait_for(lock, std::chrono::milliseconds(200));
        const size_t done = done_;
        lock.unlock();
        tick(done);
        lock.lock();
      }
    }
    for (auto& w : workers) w.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  template <typename OnRow>
  void work(OnRow& on_row) {
    try {
      while (!(stop_ && stop_->load()) && !failed_.load()) {
        const size_t i = next_.fetch_add(1);
        if (i >= todo_.size()) break;
        const size_t id = todo_[i];
        const core::RunOutput out = run_one(sweep_, replicates_, id);
        ResultRow row = make_result_row(sweep_, id, replicates_[run_replicate(sweep_, id)], out);
        std::lock_guard lock(mutex_);
        on_row(std::move(row));
        ++done_;
      }
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      failed_ = true;
    }
    std::lock_guard lock(mutex_);
    ++finished_workers_;
    cv_.notify_all();
  }

  const Sweep& sweep_;
  const std::vector<Replicate>& replicates_;
  const std::vector<size_t> todo_;
  const std::atomic<bool>* stop_;
  std::atomic<size_t> next_{0};
  std::atomic<bool> failed_{false};
  std::mutex mutex_;
  std::condition_variable cv_;
  size_t done_ = 0;
  int finished_workers_ = 0;
  std::exception_ptr error_;
};

}  // namespace

core::RunOutput run_one(const Sweep& sweep, const std::vector<Replicate>& replicates, size_t run_id,
                        bool trace) {
  core::Scenario s = replicates[run_replicate(sweep, run_id)].scenario;
  // a parameter applies to the algorithms that declare it: the expanded base spells out
  // every parameter of its own algorithm (arm_hold_ms, ...), which another algorithm of the
  // sweep (ssm) may not have
  (void)core::switch_algorithm(s.robot, sweep.study.algorithms[run_algorithm(sweep, run_id)]);
  return core::run_native(s, trace);
}

std::vector<ResultRow> run_sweep_rows(const Sweep& sweep, const std::vector<Replicate>& replicates,
                                      const std::vector<size_t>& run_ids, int jobs) {
  std::vector<ResultRow> rows;
  Pool pool(sweep, replicates, run_ids, nullptr);
  pool.run(
      resolve_jobs(jobs), [&](ResultRow row) { rows.push_back(std::move(row)); }, [](size_t) {});
  std::sort(rows.begin(), rows.end(),
            [](const ResultRow& a, const ResultRow& b) { return a.run_id < b.run_id; });
  return rows;
}

SweepOutcome run_sweep(const Sweep& sweep, const std::vector<Replicate>& replicates,
                       const SweepOptions& options) {
  SweepOutcome outcome;
  outcome.jobs = resolve_jobs(options.jobs);
  const std::filesystem::path& dir = options.out_dir;
  const std::filesystem::path results = dir / "results.csv";
  const std::vector<size_t> ids = shard_runs(sweep, options.shard);
  outcome.shard_runs = ids.size();

  // an existing DIR must hold this very sweep and shard; its finished rows are kept
  std::vector<ResultRow> rows;
  const ResumeDir resume{
      dir,           "sweep.expanded.yaml",       sweep_expanded_yaml(sweep, options.shard),
      "results.csv", results_csv_text(sweep, {}), "another sweep, shard or hribench version",
      "sweep"};
  outcome.torn_row_dropped = open_resume_dir(resume, [&](const std::filesystem::path& results) {
    ResultsFile found = read_results_file(results, sweep, /*allow_torn_tail=*/true);
    const size_t first = ids.empty() ? 0 : ids.front();
    const size_t end = ids.empty() ? 0 : ids.back() + 1;
    for (const auto& r : found.rows) {
      if (r.run_id < first || r.run_id >= end) {
        throw ResultsError(results.string(), 0,
                           fmt::format("run {} is not in shard {}/{}", r.run_id,
                                       options.shard.index, options.shard.count));
      }
    }
    // a file without a whole header holds no rows either
    rows = std::move(found.rows);
    return RowsFileState{found.good_bytes, found.torn_tail};
  });
  outcome.resumed = rows.size();

  // what is left, in run order
  std::vector<bool> done(sweep.num_runs(), false);
  for (const auto& r : rows) done[r.run_id] = true;
  std::vector<size_t> todo;
  for (size_t id : ids) {
    if (!done[id]) todo.push_back(id);
  }

  if (!todo.empty()) {
    io::AppendFile out(results);  // synced and closed also when a run throws
    const auto start = Clock::now();
    auto last_sync = start;
    bool printed = false;
    Pool pool(sweep, replicates, todo, options.stop);
    pool.run(
        outcome.jobs,
        [&](ResultRow row) {
          // one write(2) per complete row: a killed process never leaves half of one
          out.append(result_csv_line(sweep, row));
          rows.push_back(std::move(row));
        },
        [&](size_t n) {
          const auto now = Clock::now();
          if (now - last_sync > std::chrono::seconds(1)) {
            out.sync();
            last_sync = now;
          }
          if (!options.progress) return;
          const double t = std::chrono::duration<double>(now - start).count();
          const double rate = t > 0.0 ? static_cast<double>(n) / t : 0.0;
          const size_t total_done = outcome.resumed + n;
          const double eta = rate > 0.0 ? static_cast<double>(todo.size() - n) / rate : -1.0;
          std::fprintf(stderr, "\r%zu/%zu runs (%.0f%%), %.0f runs/s, ETA %s   ", total_done,
                       ids.size(),
                       100.0 * static_cast<double>(total_done) /
                           static_cast<double>(std::max<size_t>(ids.size(), 1)),
                       rate, format_eta(eta).c_str());
          printed = true;
        });
    out.close();
    if (printed) std::fprintf(stderr, "\n");
    outcome.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    outcome.ran = rows.size() - outcome.resumed;
  }

  outcome.complete = rows.size() == ids.size();
  if (!outcome.complete) return outcome;
  io::write_file_atomic(results, results_csv_text(sweep, rows), io::Durability::kSynced);
  if (options.report) write_sweep_report(dir, sweep, rows, options.shard);
  return outcome;
}

}  // namespace hribench::sweep
