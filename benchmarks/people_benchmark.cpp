// Real-time factor of a native run with reactive people: 1, 6 and 20 social-force walkers
// and 6 ORCA walkers crossing a walled room past the robot for 60 s, untraced, one thread.
// Arguments: the model (1 social-force, 2 orca), the number of people, the world step
// (0 adaptive, 1 the fixed 1 ms reference), as bench_run's third argument, and the lanes
// (0 through the robot, which then answers them; 1 kept 0.9 m further out, so nobody
// comes inside its safe distance and it stands still: the people's own cost).
// docs/performance.md records the results (target: >= 10,000x with 6 people).
#include <algorithm>
#include <string>

#include <benchmark/benchmark.h>

#include "hribench/core/runner.h"

namespace hribench::core {
namespace {

// n people walking back and forth across a 10 m x 6 m room in lanes, neighbours opposite
// ways; with `clear`, the lanes 1.3 to 2.5 m to either side of the robot (its rim 0.85 m or
// more from a body, beyond the 0.5 m safe distance), 0.3 m or more from the walls.
Scenario crowd(int n, sim::HumanModelKind model, bool clear) {
  Scenario s;
  s.name = "bench-people";
  s.duration_s = 60.0;
  s.robot.algorithm = controller::AlgorithmId::kBaseFirst;
  for (int i = 0; i < n; ++i) {
    sim::HumanSpec h;
    double y = -2.5 + 5.0 * (i + 0.5) / n;
    if (clear) {
      // half the lanes on each side, evenly from 1.3 to 2.5 m out
      const int side = n / 2 > 0 ? n / 2 : 1, k = i % side;
      const double out = side > 1 ? 1.3 + 1.2 * k / (side - 1) : 1.9;
      y = i < side ? -out : out;
    }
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
  Scenario s = crowd(static_cast<int>(state.range(1)), model, state.range(3) == 1);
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
