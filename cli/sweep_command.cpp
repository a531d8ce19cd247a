// hribench sweep SWEEP.yaml [--out DIR] [--jobs N] [--shard K/N] [--no-report] [--replays]
//                [--reference-step | --adaptive-step]
#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <unistd.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/io/dir_lock.h"
#include "hribench/sweep/expansion.h"
#include "hribench/sweep/runner.h"
#include "worst_replays.h"

namespace hribench::cli {
namespace {

/// Exit status of a sweep stopped by SIGINT or SIGTERM (128 + SIGINT, as shells report).
constexpr int kInterrupted = 130;

/// The most worker threads --jobs may ask for: beyond it the threads only queue for the
/// cores, and thread creation itself can fail (which would end the process).
constexpr int kMaxJobs = 256;

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) {
  g_stop.store(true);
  // a second signal ends the process at once; every row written so far is kept
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

struct SweepArgs {
  std::string sweep;
  std::string out;
  int jobs = 0;
  std::string shard = "1/1";
  bool no_report = false;
  bool replays = false;
  bool reference_step = false;
  bool adaptive_step = false;
};

void run(const SweepArgs& args) {
  // everything is read and checked before anything is written
  const auto shard = sweep::parse_shard(args.shard);
  if (!shard) {
    throw CommandError(kBadInput,
                       fmt::format("--shard: expected K/N with 1 <= K <= N <= {}, got '{}'",
                                   sweep::kMaxShards, args.shard));
  }
  const sweep::Sweep sweep = sweep::load_sweep_file(args.sweep);
  std::vector<sweep::Replicate> replicates = sweep::expand_sweep(sweep);
  if (args.adaptive_step || args.reference_step) {
    const core::StepMode mode =
        args.adaptive_step ? core::StepMode::kAdaptive : core::StepMode::kReference;
    for (sweep::Replicate& r : replicates) r.scenario.step_mode = mode;
  }
  sweep::SweepOptions options;
  options.out_dir = args.out.empty() ? std::filesystem::path("out") / ("sweep-" + sweep.study.name)
                                     : std::filesystem::path(args.out);
  options.jobs = args.jobs;
  options.shard = *shard;
  options.progress = ::isatty(STDERR_FILENO) != 0;
  options.report = !args.no_report;
  options.stop = &g_stop;

  // one process per DIR: two would interleave their rows of results.csv
  const io::DirLock lock(options.out_dir, "hribench sweep " + args.sweep);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  const sweep::SweepOutcome outcome = sweep::run_sweep(sweep, replicates, options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  const std::string dir = options.out_dir.string();
  const std::string shard_note =
      shard->whole() ? "" : fmt::format(" (shard {}/{})", shard->index, shard->count);
  if (outcome.torn_row_dropped) {
    fmt::print(stderr, "hribench: dropped a torn last row of {}/results.csv\n", dir);
  }
  if (!outcome.complete) {
    throw CommandError(
        kInterrupted,
        fmt::format("interrupted: {}/results.csv keeps {} of {} runs{}; run the "
                    "same command again to resume",
                    dir, outcome.resumed + outcome.ran, outcome.shard_runs, shard_note));
  }
  const size_t replays = args.replays ? write_worst_replays(options.out_dir, sweep, replicates) : 0;
  const double rate =
      outcome.wall_s > 0.0 ? static_cast<double>(outcome.ran) / outcome.wall_s : 0.0;
  fmt::print("{}: {} runs{}, {} resumed, {} run in {:.2f} s on {} thread(s) ({:.0f} runs/s){}\n",
             dir, outcome.shard_runs, shard_note, outcome.resumed, outcome.ran, outcome.wall_s,
             outcome.jobs, rate, options.report ? fmt::format("; see {}/report.md", dir) : "");
  if (args.replays) fmt::print("{}/worst: {} replays of the worst runs\n", dir, replays);
}

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run a sweep (YAML: base scenario, algorithms, what varies); write DIR/results.csv, "
      "DIR/report.md with figures, DIR/sweep.expanded.yaml. Resumes an interrupted sweep.");
  cmd->add_option("sweep", args->sweep, "Sweep file (YAML); see docs/sweeps.md")->required();
  cmd->add_option("--out", args->out, "Output directory (default: out/sweep-<name>)")
      ->check(kNonEmpty);
  cmd->add_option("--jobs", args->jobs,
                  fmt::format("Worker threads, 1 to {} (default: the core count)", kMaxJobs))
      ->check(CLI::Range(1, kMaxJobs));
  cmd->add_option("--shard", args->shard,
                  "Run only slice K of N (1-based), e.g. 2/4; merge the slices with "
                  "`hribench merge` (default: 1/1, the whole sweep)");
  CLI::Option* no_report =
      cmd->add_flag("--no-report", args->no_report,
                    "Write results.csv only (a shard's report is rebuilt by merge anyway)");
  cmd->add_flag("--replays", args->replays,
                "Also run the worst run (lowest min clearance) of each algorithm and grid "
                "point again with a trace into DIR/worst/ALGORITHM-pPOINT/, with its "
                "replay.html, linked from report.md")
      ->excludes(no_report);
  CLI::Option* reference = cmd->add_flag("--reference-step", args->reference_step,
                                         "Step every run's world on the fixed 1 ms grid "
                                         "throughout: the reference the adaptive step is tested "
                                         "against");
  cmd->add_flag(
         "--adaptive-step", args->adaptive_step,
         "Step every run's world in long steps where nothing can change an outcome, on the 1 ms "
         "grid elsewhere: same events, clearances within 1 mm (docs/performance.md); the "
         "default")
      ->excludes(reference);
  cmd->callback([args] { run(*args); });
}

const CommandRegistration kRegistration{50, add_sweep_command};

}  // namespace
}  // namespace hribench::cli
