// The `ssm:` section of a scenario file (speed and separation monitoring, ssm.h), read
// through the strict YAML layer: every key a number with a unit, a default and a range.
#ifndef HRIBENCH_CORE_SSM_YAML_H_
#define HRIBENCH_CORE_SSM_YAML_H_

#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/core/ssm.h"
#include "hribench/core/strict_yaml.h"

namespace hribench::core {

/// Reads the `ssm:` map `v` (null: every default). An unknown key, a non-number or a value
/// outside its range is a YamlError at its file:line:col.
SsmSpec read_ssm(const StrictReader& reader, const YamlValue& v);

/// The section with every key, defaults included; read_ssm of it gives `spec` back.
YAML::Node ssm_to_yaml(const SsmSpec& spec);

/// The section's keys, in file order (for docs/scenarios.md's test).
std::vector<std::string_view> ssm_keys();

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_SSM_YAML_H_
