// Real-time factor of a native run with reactive people: 1, 6 and 20 social-force walkers
// and 6 ORCA walkers crossing a walled room past the robot for 60 s, untraced, one thread.
// Arguments: the model (1 social-force, 2 orca), the number of people, the world step
// (0 adaptive, 1 the fixed 1 ms reference), as bench_run's third argument, and the lanes
// (0 through the robot, which then answers them; 1 kept 0.9 m further out, so nobody
// comes inside its safe distance and it stands still: the people's own cost).
// docs/performance.md records the results (target: >= 10,000x with 6 people).
#include <string>

#include <benchmark/benchmark.h>

#include "crowd_scenario.h"
#include "hribench/core/runner.h"

namespace hribench::core {
namespace {

void BM_People(benchmark::State& state) {
  const auto model = static_cast<sim::HumanModelKind>(state.range(0));
  Scenario s = crowd_scenario(static_cast<int>(state.range(1)), model, state.range(3) == 1);
  s.name = "bench-people";
  s.step_mode = state.range(2) == 0 ? StepMode::kAdaptive : StepMode::kReference;
  for (auto _ : state) {
    RunOutput r = run_native(s, false);
    benchmark::DoNotOptimize(r.summary.min_clearance_m);
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      s.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(model == sim::HumanModelKind::kOrca ? "orca" : "social-force") + " x" +
                 std::to_string(state.range(1)) +
                 (state.range(2) == 0 ? " adaptive" : " reference") +
                 (state.range(3) == 1 ? " clear" : ""));
}
BENCHMARK(BM_People)
    ->ArgsProduct({{1}, {1, 6, 20}, {0, 1}, {0}})
    ->Args({2, 6, 0, 0})
    ->Args({2, 6, 1, 0})
    ->ArgsProduct({{1, 2}, {6}, {0, 1}, {1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hribench::core

BENCHMARK_MAIN();
