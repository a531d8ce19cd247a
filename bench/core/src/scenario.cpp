#include "hribench/core/scenario.h"

#include "hribench/core/robot_params.h"

#include <cmath>
#include <numbers>

namespace hribench::core {
controller::ParamValues Scenario::params() const {
  return resolve_params(robot, source);
}

std::optional<int32_t> Scenario::param(std::string_view name) const {
  const controller::ParamTable table = controller::algorithm_params(robot.algorithm);
  const std::string key(name);
  const int8_t id = controller::find_param(controller::algorithm_param_text(robot.algorithm),
                                           table.count, key.c_str());
  if (id < 0) return std::nullopt;
  return params().value[id];
}

sim::WorldModel Scenario::world_model() const {
  sim::WorldModel m;
  m.platform = platform;
  m.sonar = sensors;
  for (const auto& h : humans) m.humans.emplace_back(h);
  m.obstacles = obstacles;
  m.people_period_s = 1.0 / people_rate_hz;
  m.robot_start = robot.start;
  m.robot_heading_rad = robot.heading_deg * std::numbers::pi / 180.0;
  return m;
}

}  // namespace hribench::core
