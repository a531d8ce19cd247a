// hribench search SEARCH.yaml [--out DIR] [--budget N] [--seed N] [--jobs N]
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
#include "hribench/plot/figure_report.h"
#include "hribench/repro/figure_data.h"
#include "hribench/repro/panels.h"
#include "hribench/search/report.h"
#include "hribench/search/runner.h"
#include "hribench/search/spec.h"

namespace hribench::cli {
namespace {

/// Exit status of a search stopped by SIGINT or SIGTERM (128 + SIGINT, as shells report).
constexpr int kInterrupted = 130;
/// The most worker threads --jobs may ask for (as for sweeps).
constexpr int kMaxJobs = 256;

std::atomic<bool> g_stop{false};

extern "C" void on_search_stop_signal(int) {
  g_stop.store(true);
  // a second signal ends the process at once; every row written so far is kept
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

struct SearchArgs {
  std::string search;
  std::string out;
  size_t budget = 0;
  std::optional<uint64_t> seed;
  int jobs = 0;
};

void run(const SearchArgs& args) {
  // everything is read and checked before anything is written
  search::Search s = search::load_search_file(args.search);
  if (args.budget > 0) {
    s.budget = args.budget;
    s.population = s.population_given ? std::min(s.population, s.budget)
                                      : search::default_population(s.budget);
    if (s.population < 2) {
      throw CommandError(kBadInput, "--budget: at least 2 runs (one CEM iteration of 2 cases)");
    }
  }
  if (args.seed) {
    s.study.seed = *args.seed;
    search::check_bounds(s);
  }
  const std::filesystem::path dir = args.out.empty()
                                        ? std::filesystem::path("out") / ("search-" + s.study.name)
                                        : std::filesystem::path(args.out);
  search::SearchOptions options;
  options.out_dir = dir;
  options.jobs = args.jobs;
  options.progress = ::isatty(STDERR_FILENO) != 0;
  options.stop = &g_stop;

  // one process per DIR: two would interleave their rows of runs.csv
  const io::DirLock lock(dir, "hribench search " + args.search);
  std::signal(SIGINT, on_search_stop_signal);
  std::signal(SIGTERM, on_search_stop_signal);
  const search::SearchOutcome outcome = search::run_search(s, options);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (outcome.torn_row_dropped) {
    fmt::print(stderr, "hribench: dropped a torn last row of {}/runs.csv\n", dir.string());
  }
  if (!outcome.complete) {
    throw CommandError(
        kInterrupted, fmt::format("interrupted: {}/runs.csv keeps {} of {} runs; run the same "
                                  "command again to resume",
                                  dir.string(), outcome.resumed + outcome.ran, outcome.total_runs));
  }
  const std::vector<search::WorstCase> worst = search::write_search_outputs(dir, s, outcome);
  // the figures of `hribench figures`, drawn from each run directory as written
  for (const auto& w : worst) {
    repro::draw_run_figures(w.run_dir, w.scenario, repro::read_figure_run(w.run_dir));
  }
  const double rate =
      outcome.wall_s > 0.0 ? static_cast<double>(outcome.ran) / outcome.wall_s : 0.0;
  fmt::print("{}: {} runs, {} resumed, {} run in {:.2f} s on {} thread(s) ({:.0f} runs/s)\n",
             dir.string(), outcome.total_runs, outcome.resumed, outcome.ran, outcome.wall_s,
             outcome.jobs, rate);
  for (const auto& w : worst) {
    const search::AlgorithmSearch* as = nullptr;
    for (const auto& a : outcome.algorithms) {
      if (controller::algorithm_name(a.algorithm) == w.label) as = &a;
    }
    if (as == nullptr) continue;
    const search::Case& c = search::worst_case(s, *as);
    fmt::print("  {}: worst {} = {} ({}); {}\n", w.label, s.objective.metric,
               c.objective ? fmt::format("{:.4g}", *c.objective) : "null",
               w.by_random ? "random search" : "CEM", w.yaml.string());
  }
  fmt::print("  worst of all: {}, run directory {}/ with figures; see {}/report.md\n",
             (dir / "worst.yaml").string(), (dir / "worst").string(), dir.string());
}

void add_search_command(CLI::App& app) {
  auto args = std::make_shared<SearchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "search",
      "Search for the worst case a person can make within bounds (YAML: base scenario, "
      "algorithms, bounds, objective, budget) by the cross-entropy method, beside a random "
      "search of the same budget; write DIR/worst.yaml with its run directory, "
      "DIR/progress.csv with a figure, DIR/report.md. Resumes an interrupted search.");
  cmd->add_option("search", args->search, "Search file (YAML); see docs/search.md")->required();
  cmd->add_option("--out", args->out, "Output directory (default: out/search-<name>)")
      ->check(kNonEmpty);
  cmd->add_option("--budget", args->budget,
                  "Runs per algorithm and method, overriding the file's `budget`")
      ->check(CLI::Range(2, 1'000'000));
  cmd->add_option("--seed", args->seed, "Root seed of the proposals, overriding the file's");
  cmd->add_option("--jobs", args->jobs,
                  fmt::format("Worker threads, 1 to {} (default: the core count)", kMaxJobs))
      ->check(CLI::Range(1, kMaxJobs));
  cmd->callback([args] { run(*args); });
}

const CommandRegistration kRegistration{52, add_search_command};

}  // namespace
}  // namespace hribench::cli
