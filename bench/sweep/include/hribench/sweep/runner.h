// Running a sweep into a directory: threads on one machine, one shard of many, and resume.
//
// Crash safety: results.csv is opened for appending and every finished run is appended as
// one complete line by a single write(2), then the file is fdatasync'd about once a
// second and at the end. A process that is killed (SIGKILL included) therefore keeps every
// row it wrote, and a row is never half written by a killed process; after a power cut
// the last line may be cut short, and the resume drops that torn line. When every run of
// the shard is done, results.csv is rewritten in run_id order (temporary file, fsync,
// rename), and the report is drawn.
#ifndef HRIBENCH_SWEEP_RUNNER_H_
#define HRIBENCH_SWEEP_RUNNER_H_

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "hribench/sweep/expansion.h"
#include "hribench/sweep/results.h"

namespace hribench::sweep {

/// How run_sweep runs.
struct SweepOptions {
  std::filesystem::path out_dir;  ///< DIR: results.csv, report.md, sweep.expanded.yaml.
  int jobs = 0;                   ///< Worker threads; 0: the core count.
  Shard shard;                    ///< The slice to run; default the whole sweep.
  bool progress = false;          ///< Print a progress line (done, rate, ETA) on stderr.
  bool report = true;             ///< Write report.md and figures once the shard is done.
  /// When set and true, workers finish the runs in flight and run_sweep returns early
  /// (a signal handler sets it). nullptr: never stop.
  const std::atomic<bool>* stop = nullptr;
};

/// What run_sweep did.
struct SweepOutcome {
  size_t shard_runs = 0;          ///< Runs in the shard.
  size_t resumed = 0;             ///< Runs found done in DIR/results.csv and skipped.
  size_t ran = 0;                 ///< Runs done now.
  bool torn_row_dropped = false;  ///< A torn last row was found and dropped.
  bool complete = false;          ///< Every run of the shard is in results.csv.
  double wall_s = 0.0;            ///< Wall time spent running, s.
  int jobs = 1;                   ///< Worker threads used.
};

/// Runs the shard's runs of `sweep` (whose expansion is `replicates`) that DIR does not
/// hold yet, appending each to DIR/results.csv. A DIR that holds a different sweep or
/// shard, or a results.csv that is damaged other than in its last line, throws
/// ResultsError before anything is written.
SweepOutcome run_sweep(const Sweep& sweep, const std::vector<Replicate>& replicates,
                       const SweepOptions& options);

// run_sweep_rows is not used by the commands: it is public for the tests and the
// benchmarks, which run a sweep's runs without a directory.

/// Runs `run_ids` of the sweep in memory on `jobs` threads (0: the core count) and returns
/// their rows in run_id order. The rows do not depend on `jobs`.
std::vector<ResultRow> run_sweep_rows(const Sweep& sweep, const std::vector<Replicate>& replicates,
                                      const std::vector<size_t>& run_ids, int jobs);

/// The run of `run_id`: its replicate's scenario with its algorithm, run natively, with a
/// trace when `trace` (default: without). A run is a pure function of these, so a re-run
/// with the trace on has the metrics of the row the sweep wrote (`sweep --replays` uses
/// that to draw the worst runs again).
core::RunOutput run_one(const Sweep& sweep, const std::vector<Replicate>& replicates, size_t run_id,
                        bool trace = false);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_RUNNER_H_
