// The scenario's `faults:` list, read strictly (strict_yaml.h) and written back. Each item
// is a map: target ("sonar[1]".."sonar[6]", "sonar[*]", "motor[1]".."motor[3]",
// "servo[1]", "servo[2]", "mcu", "serial"), type, a window (from_s, until_s; mcu faults
// at_s) and the type's parameters (docs/faults.md, docs/scenarios.md).
#ifndef HRIBENCH_CORE_FAULTS_YAML_H_
#define HRIBENCH_CORE_FAULTS_YAML_H_

#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/core/faults.h"
#include "hribench/core/strict_yaml.h"

namespace hribench::core {

/// Reads a `faults:` value (null: none). Throws YamlError at the offending node: an unknown
/// target or type, a key the type does not take, a missing parameter, a value out of its
/// range, until_s not after from_s, a window beyond `duration_s`.
std::vector<FaultSpec> read_faults(const StrictReader& reader, const YamlValue& value);

/// Checks rules that need the whole scenario: every window starts before `duration_s`.
/// `faults_node` is the `faults:` value the list was read from (for positions).
void check_faults(const StrictReader& reader, const YAML::Node& faults_node,
                  const std::vector<FaultSpec>& faults, double duration_s);

/// The target as the file writes it: "sonar[1]", "sonar[*]", "motor[2]", "mcu".
std::string fault_target_text(const FaultSpec& fault);

/// The keys and values a fault's type takes besides target and type, in table order
/// (from_s, until_s or at_s first): what summary.json writes for it.
std::vector<std::pair<std::string, double>> fault_parameters(const FaultSpec& fault);

/// The list as YAML, each fault with the keys its type takes; read_faults gives it back.
YAML::Node faults_to_yaml(const std::vector<FaultSpec>& faults);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_FAULTS_YAML_H_
