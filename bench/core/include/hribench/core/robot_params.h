// The algorithm's declared parameters on the host: reading `robot.params:` (and the old
// `robot:` spellings of the paper's three parameters and the arm mapping), writing them
// back, `--param NAME=VALUE`, and the host view of an algorithm's table for listings.
// Everything here reads controller::algorithm_params() and algorithm_param_text(): the one
// table each algorithm declares (controller/params.h).
#ifndef HRIBENCH_CORE_ROBOT_PARAMS_H_
#define HRIBENCH_CORE_ROBOT_PARAMS_H_

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/core/scenario.h"
#include "hribench/core/strict_yaml.h"

namespace hribench::core {

/// One declared parameter, host side.
struct ParamInfo {
  std::string name;                  ///< "safe_distance_mm".
  std::string unit;                  ///< "mm"; "" for a choice.
  std::vector<std::string> choices;  ///< A choice's names for min..max; empty for a number.
  int32_t default_value = 0;         ///< In the unit.
  int32_t min_value = 0;             ///< Inclusive.
  int32_t max_value = 0;             ///< Inclusive.
  std::string description;           ///< One line.
};

/// The parameters `algorithm` declares, in id order.
std::vector<ParamInfo> algorithm_param_info(controller::AlgorithmId algorithm);

/// A value as written in files and listings: a choice's name, else the integer.
std::string param_value_text(const ParamInfo& p, int32_t value);

/// An old `robot:` key that spells a declared parameter in other units: robot.<key> (in
/// key units) is robot.params.<param> = round(value * per_key_unit).
struct ParamAlias {
  std::string_view key;    ///< "safe_distance_m".
  std::string_view param;  ///< "safe_distance_mm".
  double per_key_unit;     ///< 1000 (mm per m); 0 for a choice, read by name.
  Range range;             ///< The old key's plausible range (checked as before).
};

/// The old spellings, in the order they are written.
std::span<const ParamAlias> param_aliases();

/// The robot: keys these spellings add to the section's own ("params" and the aliases).
std::vector<std::string_view> robot_param_keys();

/// Reads `params:` and the alias keys of the robot section `robot` into out.params, after
/// out.algorithm is read. An unknown name (the message lists the valid ones, with a
/// did-you-mean), a value that is not a number or a choice's name, a value out of range, or
/// one parameter given in both spellings is a YamlError at the offending node.
void read_robot_params(const StrictReader& reader, const YamlEntries& robot, RobotSpec& out);

/// How write_robot_params spells the paper parameters.
enum class ParamSpelling {
  kAliases,    ///< The old robot: keys, defaults included (files written before stay equal);
               ///< robot.params only for parameters without an alias that are set.
  kCanonical,  ///< Every declared parameter under robot.params, defaults included.
};

/// Adds the algorithm's parameters to the robot map `map`.
void write_robot_params(const RobotSpec& robot, ParamSpelling spelling, YAML::Node& map);

/// Every declared parameter of robot.algorithm with robot.params applied; throws
/// InputError in `source` (no position) for a name the algorithm does not declare or a
/// value out of its range.
controller::ParamValues resolve_params(const RobotSpec& robot, const std::string& source);

/// Applies one `--param NAME=VALUE` to `robot` (VALUE in NAME's unit, or a choice's name).
/// A malformed text, an unknown name (with the valid ones and a did-you-mean) or a bad value
/// throws InputError whose file is "--param".
void apply_param_override(RobotSpec& robot, std::string_view text);

/// Puts `algorithm` in robot.algorithm and keeps of robot.params only the names it declares
/// too (a name means the same thing for every algorithm that declares it, e.g.
/// safe_distance_mm). A scenario written for the paper's algorithms can so run under any
/// other (--algorithm, a sweep's `algorithms:`); the names left out are returned, in order,
/// so that a command can say so.
std::vector<std::string> switch_algorithm(RobotSpec& robot, controller::AlgorithmId algorithm);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_ROBOT_PARAMS_H_
