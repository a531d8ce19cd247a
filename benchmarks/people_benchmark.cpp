// Real-time factor of a native run with reactive people: 1, 6 and 20 social-force walkers
// and 6 ORCA walkers crossing a walled room past the robot for 60 s, untraced, one thread.
// docs/performance.md records the results (target: >= 10,000x with 6 people).
#include <string>

#include <benchmark/benchmark.h>

#include "hribench/core/runner.h"

namespace hribench::core {
namespace {

// n people walking back and forth across a 10 m x 6 m room in lanes, neighbours opposite ways.
Scenario crowd(int n, sim::HumanModelKind model) {
  Scenario s;
  s.name = "bench-people";
  s.duration_s = 60.0;
  s.robot.algorithm = controller::AlgorithmId::kBaseFirst;
  for (int i = 0; i < n; ++i) {
    sim::HumanSpec h;
    const double y = -2.5 + 5.0 * (i + 0.5) / n;
    const double x = i % 2 == 0 ? -4.5 : 4.5;
    h.start = {x, y};
    h.model = model;
    h.desired_speed_mps = model == sim::HumanModelKind::kOrca ? 1.0 : 1.2;
    sim::Leg there, back;
    there.target = {-x, y};
    back.target = {x, y};
    for (int k = 0; k < 4; ++k) {
      h.path.push_back(there);
      h.path.push_back(back);
    }
    s.humans.push_back(h);
  }
  s.obstacles.push_back({{-6.0, 3.0}, {6.0, 3.2}});
  s.obstacles.push_back({{-6.0, -3.2}, {6.0, -3.0}});
  return s;
}

void BM_People(benchmark::State& state) {
  const auto model = static_cast<sim::HumanModelKind>(state.range(0));
  const Scenario s = crowd(static_cast<int>(state.range(1)), model);
  for (auto _ : state) {
    RunOutput r = run_native(s, false);
    benchmark::DoNotOptimize(r.summary.min_clearance_m);
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      s.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(model == sim::HumanModelKind::kOrca ? "orca" : "social-force") + " x" +
                 std::to_string(state.range(1)));
}
BENCHMARK(BM_People)->Args({1, 1})->Args({1, 6})->Args({1, 20})->Args({2, 6})->Unit(
    benchmark::kMillisecond);

}  // namespace
}  // namespace hribench::core

BENCHMARK_MAIN();
