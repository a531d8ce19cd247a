// Sweep throughput: 10,000 runs of a 60 s scenario through run_sweep (expansion excluded,
// results.csv appends included), on 1 and on 2 worker threads, with the adaptive and the
// reference world step. Reports runs per second and
// the real-time factor (simulated seconds per wall second). The issue's target: all
// 10,000 in under 30 s on 2 cores. Results are recorded in docs/sweeps.md.
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "hribench/sweep/expansion.h"
#include "hribench/sweep/runner.h"
#include "hribench/sweep/spec.h"
#include "hribench/sweep/sweep_stats.h"

namespace hribench::sweep {
namespace {

// The 60 s scenario of run_benchmark.cpp (approach, wait, leave, come back), as a sweep:
// both algorithms, 5,000 replicates each with their own seed and a drawn sensor dropout.
constexpr const char* kSweep = R"(
name: bench-sweep-60s
algorithms: [arm-first, base-first]
runs_per_point: 5000
seed: 1
vary:
  sensors.dropout_prob: {uniform: [0.0, 0.1]}
scenario:
  name: bench-60s
  duration_s: 60
  robot: {start: [0, 0], algorithm: arm-first}
  humans:
    - start: [2.5, 0]
      path:
        - {go: [0.6, 0], speed_mps: 0.5}
        - {wait_s: 3}
        - {go: [2.5, 1.0], speed_mps: 0.8}
        - {go: [-0.5, 0.8], speed_mps: 0.3}
        - {wait_s: 3}
        - {go: [2.0, -2.0], speed_mps: 1.0}
)";

struct Fixture {
  Sweep sweep = parse_sweep(YAML::Load(kSweep), "bench-sweep.yaml", ".");
  std::vector<Replicate> replicates = expand_sweep(sweep);
  /// The same replicates with the other world step (as `hribench sweep --reference-step`
  /// or `--adaptive-step` sets it).
  std::vector<Replicate> other_step = [this] {
    std::vector<Replicate> r = replicates;
    for (Replicate& x : r) {
      x.scenario.step_mode = x.scenario.step_mode == core::StepMode::kAdaptive
                                 ? core::StepMode::kReference
                                 : core::StepMode::kAdaptive;
    }
    return r;
  }();
  const std::vector<Replicate>& with(core::StepMode mode) const {
    return replicates.front().scenario.step_mode == mode ? replicates : other_step;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

std::filesystem::path scratch_dir() {
  return std::filesystem::temp_directory_path() /
         ("hribench-sweep-bench-" + std::to_string(::getpid()));
}

void BM_Sweep10k(benchmark::State& state) {
  const Fixture& f = fixture();
  const int jobs = static_cast<int>(state.range(0));
  const core::StepMode mode =
      state.range(1) != 0 ? core::StepMode::kReference : core::StepMode::kAdaptive;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(scratch_dir());
    SweepOptions o;
    o.out_dir = scratch_dir();
    o.jobs = jobs;
    o.report = false;
    state.ResumeTiming();
    const SweepOutcome out = run_sweep(f.sweep, f.with(mode), o);
    benchmark::DoNotOptimize(out.ran);
  }
  std::filesystem::remove_all(scratch_dir());
  const double runs = static_cast<double>(f.sweep.num_runs() * state.iterations());
  state.counters["runs_per_s"] = benchmark::Counter(runs, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(runs * f.sweep.study.scenario.duration_s, benchmark::Counter::kIsRate);
  state.SetLabel(std::to_string(f.sweep.num_runs()) + " runs, " + std::to_string(jobs) +
                 " thread(s), " + (mode == core::StepMode::kReference ? "reference" : "adaptive") +
                 " step");
}
// arguments: threads, reference step (1) or adaptive (0)
BENCHMARK(BM_Sweep10k)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

// What a sweep costs around the runs: expanding the file into validated scenarios, and
// the report (statistics of every metric and the figures) for the 10,000 rows.
void BM_Expand10k(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    auto reps = expand_sweep(f.sweep);
    benchmark::DoNotOptimize(reps.data());
  }
}
BENCHMARK(BM_Expand10k)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Stats10k(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<size_t> ids(f.sweep.num_runs());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  static const std::vector<ResultRow> rows = run_sweep_rows(f.sweep, f.replicates, ids, 0);
  for (auto _ : state) {
    const SweepStats s = compute_sweep_stats(f.sweep, rows);
    benchmark::DoNotOptimize(s.cells.data());
  }
}
BENCHMARK(BM_Stats10k)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace hribench::sweep

BENCHMARK_MAIN();
