// Real-time factor of a native run: simulated seconds per wall second. Arguments:
// algorithm (its index in HRIBENCH_ALGORITHMS: every one is run), traced (1) or not, reference step
// (1) or adaptive (0).
#include <benchmark/benchmark.h>

#include "hribench/core/runner.h"

namespace hribench::core {
namespace {

// One person walking the paper-like 60 s loop: approach, wait, leave, come back.
Scenario sixty_second_scenario() {
  Scenario s;
  s.name = "bench-60s";
  s.duration_s = 60.0;
  sim::HumanSpec h;
  h.start = {2.5, 0.0};
  auto go = [](double x, double y, double v) {
    sim::Leg l;
    l.target = {x, y};
    l.speed_mps = v;
    return l;
  };
  sim::Leg wait;
  wait.is_wait = true;
  wait.wait_s = 3.0;
  h.path = {go(0.6, 0.0, 0.5),  wait, go(2.5, 1.0, 0.8),
            go(-0.5, 0.8, 0.3), wait, go(2.0, -2.0, 1.0)};
  s.humans.push_back(h);
  return s;
}

void BM_Run60s(benchmark::State& state) {
  Scenario s = sixty_second_scenario();
  s.robot.algorithm = static_cast<controller::AlgorithmId>(state.range(0));
  const bool trace = state.range(1) != 0;
  s.step_mode = state.range(2) != 0 ? StepMode::kReference : StepMode::kAdaptive;
  for (auto _ : state) {
    RunOutput r = run_native(s, trace);
    benchmark::DoNotOptimize(r.summary.min_clearance_m);
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      s.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(controller::algorithm_name(s.robot.algorithm)) +
                 (trace ? " traced" : "") +
                 (s.step_mode == StepMode::kReference ? " reference-step" : " adaptive"));
}
// every registered algorithm (the first argument ranges over HRIBENCH_ALGORITHMS)
BENCHMARK(BM_Run60s)
    ->ArgsProduct({benchmark::CreateDenseRange(0, controller::kNumAlgorithms - 1, 1),
                   {0, 1},
                   {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hribench::core

BENCHMARK_MAIN();
