#include "hribench/core/runner.h"

#include "hribench/controller/algorithms.h"
#include "hribench/core/native_board.h"

namespace hribench::core {

RunOutput run_native(const Scenario& scenario, bool trace) {
  const sim::WorldModel model = scenario.world_model();
  WorldDriver world(scenario, model, trace);
  NativeBoard board(world);
  controller::AlgorithmSet algorithms;
  controller::Algorithm& algorithm = algorithms.get(scenario.robot.algorithm);
  algorithm.begin(board, scenario.params());
  while (!world.finished()) {
    const int64_t start_us = world.now_us();
    algorithm.loop(board);
    board.advance(kFirmwareCosts.loop_us);
    // the loop's own cost keeps even a pass that neither pings nor waits from taking no
    // simulated time, so the run always ends
    static_assert(kFirmwareCosts.loop_us > 0);
    if (!world.finished()) world.metrics().on_loop(world.now_us() - start_us);
  }
  return world.finish(scenario);
}

}  // namespace hribench::core
