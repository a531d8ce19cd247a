// Real-time factor of firmware-in-the-loop: simulated seconds per wall second of the
// firmware ELF on simavr against the world, on the paper's 20 s scenario 1 (docs/fil.md).
#include <string>

#include <benchmark/benchmark.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/fil/fil_runner.h"

namespace hribench::fil {
namespace {

void BM_Fil(benchmark::State& state) {
  core::Scenario s = core::load_scenario_file(HRIBENCH_SCENARIO_DIR "/paper-s1.yaml");
  s.robot.algorithm = static_cast<controller::AlgorithmId>(state.range(0));
  const bool trace = state.range(1) != 0;
  uint64_t cycles = 0;
  for (auto _ : state) {
    const FilOutput out = run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = trace});
    cycles = out.stats.cycles;
    benchmark::DoNotOptimize(out.run.summary.min_clearance_m);
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      s.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // simulated AVR clock per wall second, in MHz
  state.counters["avr_MHz"] = benchmark::Counter(
      static_cast<double>(cycles) * 1e-6 * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
  state.SetLabel(std::string(s.name) + " " + controller::algorithm_name(s.robot.algorithm) +
                 (trace ? " traced" : ""));
}
BENCHMARK(BM_Fil)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hribench::fil

BENCHMARK_MAIN();
