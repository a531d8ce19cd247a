#include "hribench/core/scenario.h"

#include <cmath>
#include <numbers>

namespace hribench::core {
namespace {

uint16_t to_ms(double s) {
  return static_cast<uint16_t>(std::lround(s * 1000.0));
}

}  // namespace

controller::Params Scenario::params() const {
  controller::Params p;
  p.safe_distance_mm = static_cast<uint16_t>(std::lround(robot.safe_distance_m * 1000.0));
  p.arm_hold_ms = to_ms(robot.arm_hold_s);
  p.base_hold_ms = to_ms(robot.base_hold_s);
  p.arm_mapping = robot.arm_mapping;
  return p;
}

sim::WorldModel Scenario::world_model() const {
  sim::WorldModel m;
  m.platform = platform;
  m.sonar = sensors;
  for (const auto& h : humans) m.humans.emplace_back(h);
  m.obstacles = obstacles;
  m.robot_start = robot.start;
  m.robot_heading_rad = robot.heading_deg * std::numbers::pi / 180.0;
  return m;
}

}  // namespace hribench::core
