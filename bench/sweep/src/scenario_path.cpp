#include "hribench/sweep/scenario_path.h"

#include <cctype>
#include <charconv>

#include <fmt/format.h>

#include "hribench/core/strict_yaml.h"

namespace hribench::sweep {

using core::describe;

/// Splits "humans[0].path[1].speed_mps"; nullopt with `why` set when malformed.
std::optional<std::vector<PathStep>> split_path(const std::string& path, std::string* why) {
  std::vector<PathStep> steps;
  size_t i = 0;
  const auto is_name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  while (i < path.size()) {
    if (!steps.empty()) {
      if (path[i] != '.') {
        *why = fmt::format("expected '.' or '[' at character {}", i + 1);
        return std::nullopt;
      }
      ++i;
    }
    const size_t start = i;
    while (i < path.size() && is_name_char(path[i])) ++i;
    if (i == start) {
      *why = fmt::format("expected a key name at character {}", i + 1);
      return std::nullopt;
    }
    steps.push_back({false, path.substr(start, i - start), 0});
    while (i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      size_t index = 0;
      const char* first = path.data() + i + 1;
      const char* last = close == std::string::npos ? first : path.data() + close;
      const auto [end, ec] = std::from_chars(first, last, index);
      if (close == std::string::npos || close == i + 1 || ec != std::errc() || end != last) {
        *why = fmt::format("expected a list index like [0] at character {}", i + 1);
        return std::nullopt;
      }
      steps.push_back({true, "", index});
      i = close + 1;
    }
  }
  if (steps.empty()) {
    *why = "the path is empty";
    return std::nullopt;
  }
  return steps;
}

std::string apply_path(YAML::Node root, const std::vector<PathStep>& steps,
                       const YAML::Node& value) {
  YAML::Node cur;
  cur.reset(root);
  std::string where;
  for (size_t i = 0; i < steps.size(); ++i) {
    const PathStep& s = steps[i];
    const bool last = i + 1 == steps.size();
    if (!s.is_index) {
      if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);
      if (!cur.IsMap()) {
        return fmt::format("'{}' is {}, which has no key '{}'", where, describe(cur), s.key);
      }
      where += (where.empty() ? "" : ".") + s.key;
      if (last) {
        cur[s.key] = value;
        return "";
      }
      if (!cur[s.key].IsDefined() || cur[s.key].IsNull()) {
        cur[s.key] = YAML::Node(YAML::NodeType::Map);
      }
      YAML::Node next = cur[s.key];
      cur.reset(next);
    } else {
      if (!cur.IsSequence()) {
        return fmt::format("'{}' is {}, not a list, so [{}] does not exist", where, describe(cur),
                           s.index);
      }
      if (s.index >= cur.size()) {
        return fmt::format("index [{}] is past the end of '{}', which has {} item(s)", s.index,
                           where, cur.size());
      }
      where += fmt::format("[{}]", s.index);
      if (last) {
        cur[s.index] = value;
        return "";
      }
      YAML::Node next = cur[s.index];
      cur.reset(next);
    }
  }
  return "";
}

}  // namespace hribench::sweep
