#include "hribench/core/runner.h"

#include <memory>

#include "hribench/core/algorithm_instances.h"
#include "hribench/core/mcu_fault.h"
#include "hribench/core/native_board.h"

namespace hribench::core {

RunOutput run_native(const Scenario& scenario, bool trace) {
  const sim::WorldModel model = scenario.world_model();
  WorldDriver world(scenario, model, trace);
  NativeBoard board(world);
  McuFaults mcu(scenario, world);
  // the firmware's globals: a reset makes them anew
  auto algorithms = std::make_unique<AlgorithmInstances>();
  controller::Algorithm* algorithm = nullptr;
  auto start = [&](const controller::telemetry::Config& config) {
    algorithm = &algorithms->get(config.algorithm);
    board.set_algorithm_costs(algorithm_costs(config.algorithm, config.params));
    algorithm->begin(board, config.params);
  };
  if (mcu.empty()) {
    start({scenario.robot.algorithm, scenario.params()});
  } else {
    board.attach(mcu);
    start(mcu.boot(0, 0).config);
  }
  while (!world.finished()) {
    const int64_t start_us = world.now_us();
    board.begin_pass();
    algorithm->loop(board);
    if (board.down()) {
      // the part reset during the pass (mcu_fault.h): it never ends, and the firmware
      // starts again from its start-up
      const Boot b = board.reboot();
      if (world.finished()) break;
      algorithms = std::make_unique<AlgorithmInstances>();
      start(b.config);
      continue;
    }
    board.end_pass();
    // the loop's own cost keeps even a pass that neither pings nor waits from taking no
    // simulated time, so the run always ends
    static_assert(kFirmwareCosts.loop_us > 0);
    if (board.down()) continue;
    if (!world.finished()) world.on_loop(world.now_us() - start_us);
  }
  return world.finish(scenario);
}

}  // namespace hribench::core
