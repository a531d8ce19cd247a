// Private to core: the people's keys beyond start/radius_m/path (model, robot_as,
// behavior and their numbers): names of the choices, and the rules across a person's keys.
// The keys themselves sit in scenario_yaml.cpp's person table; docs/scenarios.md lists them.
#ifndef HRIBENCH_CORE_SRC_HUMAN_YAML_H_
#define HRIBENCH_CORE_SRC_HUMAN_YAML_H_

#include <string_view>

#include "hribench/core/strict_yaml.h"
#include "hribench/sim/world_model.h"

namespace hribench::core {

/// Names of the human models, in the order of sim::HumanModelKind.
inline constexpr std::string_view kHumanModelNames[] = {"scripted", "social-force", "orca"};
/// Names of robot_as, in the order of sim::RobotAs.
inline constexpr std::string_view kRobotAsNames[] = {"agent", "obstacle", "ignored"};
/// Names of the behaviours, in the order of sim::Behavior.
inline constexpr std::string_view kBehaviorNames[] = {"regular", "impassive", "surprised",
                                                      "curious", "scared",    "threatening"};
/// true / false.
inline constexpr std::string_view kBoolNames[] = {"false", "true"};

/// A person's number that may be drawn per run (desired_speed_mps, behavior_dist_m,
/// behavior_duration_s): a number (fixed), `{normal: {mean: M, std: S, min: LO, max: HI}}`
/// (all four required; min <= mean <= max) or `{uniform: [LO, HI]}` (LO <= HI), every
/// number but std in `range`. A drawn number's `value` is the spread's centre (mean, or
/// the middle of the uniform range).
void read_drawn(const StrictReader& r, const YamlValue& v, const Range& range, double& value,
                sim::Spread& spread);

/// The number as the scenario file writes it: the value, or the spread's map.
YAML::Node drawn_to_yaml(double value, const sim::Spread& spread);

/// The rules across one person's keys, after its table was read from `v`: a scripted
/// person's go legs need speed_mps; behavior is for social-force people only; an orca
/// person without desired_speed_mps walks at CrowdNav's 1.0 m/s.
void check_person(const StrictReader& r, const YamlValue& v, sim::HumanSpec& person);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_SRC_HUMAN_YAML_H_
