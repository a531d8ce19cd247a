// Scenario files: strict YAML in, Scenario out, and back.
//
// Strict means: an unknown key, a wrong type, a missing required key or an impossible value
// is an error that names the file, line and column (1-based) of the offending node
// (strict_yaml.h reads the nodes; this file holds the scenario's schema).
#ifndef HRIBENCH_CORE_SCENARIO_YAML_H_
#define HRIBENCH_CORE_SCENARIO_YAML_H_

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/core/robot_params.h"
#include "hribench/core/scenario.h"
#include "hribench/core/strict_yaml.h"

namespace hribench::core {

/// A bad scenario: the strict YAML layer's error, under the name scenario callers know.
/// what() is "FILE:LINE:COLUMN: MESSAGE" (":LINE:COLUMN" left out when the node has no
/// position, e.g. a node built in code).
using ScenarioError = YamlError;

/// Reads and validates a scenario file. Throws ScenarioError.
Scenario load_scenario_file(const std::string& path);

/// Validates a parsed YAML document; `source` names it in errors. Throws ScenarioError.
Scenario parse_scenario(const YAML::Node& root, const std::string& source);

/// Parses YAML text; `source` names it in errors. Throws ScenarioError.
Scenario parse_scenario_text(const std::string& text, const std::string& source);

/// Every key of the scenario, defaults included, in the schema's order; parse_scenario of
/// the result gives back an equal scenario. Two exceptions keep files written before
/// unchanged: `faults:` is left out when there are none and `metrics:` when it holds the
/// defaults. `spelling` picks how the paper parameters are written (robot_params.h):
/// the old robot: keys by default; kCanonical puts every parameter under robot.params (a
/// sweep that varies robot.params.NAME expands such a base).
YAML::Node scenario_to_yaml(const Scenario& scenario,
                            ParamSpelling spelling = ParamSpelling::kAliases);

/// A number key of the schema and its plausible range (core/plausible_ranges.h).
struct KeyRange {
  std::string section;  ///< "robot", "sensors", "path", ...; "" for the top level.
  std::string key;      ///< "start", "resolution_m", ...
  Range range;          ///< Its range; a point's range holds for each coordinate.
};

/// Every number key of the scenario and its range, in schema order (docs/scenarios.md
/// lists the same; a test holds the two equal).
std::vector<KeyRange> scenario_key_ranges();

/// scenario_to_yaml() as YAML text (block style, numbers in shortest round-trip form).
std::string scenario_to_yaml_text(const Scenario& scenario);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_SCENARIO_YAML_H_
