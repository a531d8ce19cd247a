// Paths into a scenario document, as a sweep's `vary:` keys write them:
// "humans[0].path[1].speed_mps". spec.cpp checks them, expansion.cpp applies them; the
// search library (bench/search) varies the same paths.
#ifndef HRIBENCH_SWEEP_SCENARIO_PATH_H_
#define HRIBENCH_SWEEP_SCENARIO_PATH_H_

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace hribench::sweep {

/// One step of a scenario path: a key or a list index.
struct PathStep {
  bool is_index = false;  ///< A list index [i] rather than a key.
  std::string key;        ///< The key, when not an index.
  size_t index = 0;       ///< The index, when is_index.
};

/// Splits "humans[0].path[1].speed_mps"; nullopt with `why` set when malformed.
std::optional<std::vector<PathStep>> split_path(const std::string& path, std::string* why);

/// Sets `value` at `steps` in `root` (a copy owned by the caller), creating map keys that
/// are missing; returns an error message, or "" on success.
std::string apply_path(YAML::Node root, const std::vector<PathStep>& steps,
                       const YAML::Node& value);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_SCENARIO_PATH_H_
