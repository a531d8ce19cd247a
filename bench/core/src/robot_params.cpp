#include "hribench/core/robot_params.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "hribench/core/plausible_ranges.h"

namespace hribench::core {
namespace {

// the paper algorithms' parameters under the keys they had before they were declared
const ParamAlias kAliases[] = {
    {"safe_distance_m", "safe_distance_mm", 1000.0, plausible::kSafeDistanceM},
    {"arm_mapping", "arm_mapping", 0.0, kAnyFinite},
    {"arm_hold_s", "arm_hold_ms", 1000.0, plausible::kHoldS},
    {"base_hold_s", "base_hold_ms", 1000.0, plausible::kHoldS},
};

std::vector<std::string> split_choices(const char* choices) {
  std::vector<std::string> out;
  if (choices == nullptr) return out;
  std::string cur;
  for (const char* c = choices; *c != '\0'; ++c) {
    if (*c == '|') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += *c;
    }
  }
  out.push_back(cur);
  return out;
}

const ParamInfo* find_info(const std::vector<ParamInfo>& infos, std::string_view name) {
  for (const auto& p : infos) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

std::vector<std::string_view> names_of(const std::vector<ParamInfo>& infos) {
  std::vector<std::string_view> names;
  for (const auto& p : infos) names.push_back(p.name);
  return names;
}

std::vector<std::string_view> views(const std::vector<std::string>& v) {
  return {v.begin(), v.end()};
}

std::string range_words(const ParamInfo& p) {
  return fmt::format("[{}, {}]{}{}", p.min_value, p.max_value, p.unit.empty() ? "" : " ", p.unit);
}

const char* algorithm_of(const RobotSpec& robot) {
  return controller::algorithm_name(robot.algorithm);
}

/// "robot.params of arm-first", the section's name in messages.
std::string params_what(const RobotSpec& robot) {
  return fmt::format("robot.params of {}", algorithm_of(robot));
}

/// A number in the parameter's unit, rounded to the nearest integer, in its range; or a
/// choice's name. nullopt with `why` set otherwise.
std::optional<int32_t> value_from_text(const ParamInfo& p, const RobotSpec& robot,
                                       std::string_view text, std::string* why) {
  if (!p.choices.empty()) {
    for (size_t i = 0; i < p.choices.size(); ++i) {
      if (p.choices[i] == text) return static_cast<int32_t>(p.min_value + i);
    }
    const std::vector<std::string_view> names = views(p.choices);
    *why = fmt::format("unknown {} '{}' {}", p.name, text, expected_list(text, names));
    return std::nullopt;
  }
  double x = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(x)) {
    *why = fmt::format("{} must be a number of {}, got '{}'", p.name, p.unit, text);
    return std::nullopt;
  }
  const double r = std::round(x);
  if (r < p.min_value || r > p.max_value) {
    *why = fmt::format("{} must be in {} (declared by {}), got {}", p.name, range_words(p),
                       algorithm_of(robot), text);
    return std::nullopt;
  }
  return static_cast<int32_t>(r);
}

}  // namespace

std::vector<ParamInfo> algorithm_param_info(controller::AlgorithmId algorithm) {
  const controller::ParamTable table = controller::algorithm_params(algorithm);
  const controller::ParamText* text = controller::algorithm_param_text(algorithm);
  std::vector<ParamInfo> out;
  for (uint8_t i = 0; i < table.count; ++i) {
    ParamInfo p;
    p.name = text[i].name;
    p.unit = text[i].unit;
    p.choices = split_choices(text[i].choices);
    p.default_value = table.limits[i].default_value;
    p.min_value = table.limits[i].min_value;
    p.max_value = table.limits[i].max_value;
    p.description = text[i].description;
    out.push_back(std::move(p));
  }
  return out;
}

std::string param_value_text(const ParamInfo& p, int32_t value) {
  const int64_t i = static_cast<int64_t>(value) - p.min_value;
  if (!p.choices.empty() && i >= 0 && i < static_cast<int64_t>(p.choices.size())) {
    return p.choices[static_cast<size_t>(i)];
  }
  return fmt::format("{}", value);
}

std::span<const ParamAlias> param_aliases() {
  return kAliases;
}

std::vector<std::string_view> robot_param_keys() {
  std::vector<std::string_view> keys;
  for (const auto& a : kAliases) keys.push_back(a.key);
  keys.push_back("params");
  return keys;
}

void read_robot_params(const StrictReader& r, const YamlEntries& robot, RobotSpec& out) {
  const std::vector<ParamInfo> infos = algorithm_param_info(out.algorithm);
  out.params.clear();
  // the old spellings first, so that robot.params can point at a clash
  std::map<std::string, const YamlEntry*, std::less<>> alias_of;
  for (const auto& a : kAliases) {
    const YamlEntry* e = robot.find(a.key);
    if (e == nullptr) continue;
    const ParamInfo* p = find_info(infos, a.param);
    if (p == nullptr) {
      r.fail(e->value.key,
             fmt::format("robot.{} sets parameter {}, which {} does not declare "
                         "(its parameters: {})",
                         a.key, a.param, algorithm_of(out), fmt::join(names_of(infos), ", ")));
    }
    int32_t v = 0;
    if (a.per_key_unit == 0.0) {
      const std::vector<std::string_view> names = views(p->choices);
      v = static_cast<int32_t>(p->min_value +
                               r.choose(e->value, names, std::string(a.key).c_str()));
    } else {
      v = static_cast<int32_t>(std::lround(r.number(e->value, a.range) * a.per_key_unit));
      v = std::clamp(v, p->min_value, p->max_value);  // the old range lies inside the table's
    }
    out.params[p->name] = v;
    alias_of[p->name] = e;
  }

  const YamlEntry* params = robot.find("params");
  if (params == nullptr) return;
  const std::string what = params_what(out);
  const std::vector<std::string_view> names = names_of(infos);
  const YamlEntries e = r.entries(params->value, what.c_str(), names);
  for (const YamlEntry& item : e.items) {
    const ParamInfo& p = *find_info(infos, item.key);
    if (const auto clash = alias_of.find(p.name); clash != alias_of.end()) {
      r.fail(item.value.key,
             fmt::format("robot.params.{} and robot.{} (line {}) set the same parameter; give one",
                         p.name, clash->second->key, clash->second->value.key.Mark().line + 1));
    }
    const YamlValue& v = item.value;
    if (!v.node.IsScalar() || (p.choices.empty() && is_quoted(v.node))) {
      r.fail(v.where(),
             fmt::format("{} must be {}, got {}", p.name,
                         p.choices.empty() ? "a number of " + p.unit : "a name", describe(v.node)));
    }
    std::string why;
    const std::optional<int32_t> value = value_from_text(p, out, v.node.Scalar(), &why);
    if (!value) r.fail(v.where(), why);
    out.params[p.name] = *value;
  }
}

void write_robot_params(const RobotSpec& robot, ParamSpelling spelling, YAML::Node& map) {
  const std::vector<ParamInfo> infos = algorithm_param_info(robot.algorithm);
  const auto value_of = [&](const ParamInfo& p) {
    const auto it = robot.params.find(p.name);
    return it != robot.params.end() ? it->second : p.default_value;
  };
  std::vector<std::string_view> written;
  if (spelling == ParamSpelling::kAliases) {
    for (const auto& a : kAliases) {
      const ParamInfo* p = find_info(infos, a.param);
      if (p == nullptr) continue;
      const int32_t v = value_of(*p);
      map[std::string(a.key)] = a.per_key_unit == 0.0
                                    ? YAML::Node(param_value_text(*p, v))
                                    : YAML::Node(format_number(v / a.per_key_unit));
      written.push_back(a.param);
    }
  }
  YAML::Node params(YAML::NodeType::Map);
  for (const auto& p : infos) {
    if (std::find(written.begin(), written.end(), p.name) != written.end()) continue;
    if (spelling == ParamSpelling::kCanonical || robot.params.contains(p.name)) {
      params[p.name] = param_value_text(p, value_of(p));
    }
  }
  // names the algorithm does not declare are kept, so that reading the file back says so
  for (const auto& [name, v] : robot.params) {
    if (find_info(infos, name) == nullptr) params[name] = fmt::format("{}", v);
  }
  if (params.size() > 0) map["params"] = params;
}

controller::ParamValues resolve_params(const RobotSpec& robot, const std::string& source) {
  const controller::ParamTable table = controller::algorithm_params(robot.algorithm);
  const std::vector<ParamInfo> infos = algorithm_param_info(robot.algorithm);
  controller::ParamValues values = controller::default_values(table);
  for (const auto& [name, v] : robot.params) {
    const int8_t id = controller::find_param(controller::algorithm_param_text(robot.algorithm),
                                             table.count, name.c_str());
    if (id < 0) {
      const std::vector<std::string_view> names = names_of(infos);
      throw InputError(source, 0, 0,
                       fmt::format("algorithm {} has no parameter '{}' {}", algorithm_of(robot),
                                   name, expected_list(name, names)));
    }
    if (!controller::param_in_range(table, static_cast<uint8_t>(id), v)) {
      const ParamInfo& p = infos[static_cast<size_t>(id)];
      throw InputError(source, 0, 0,
                       fmt::format("{} must be in {} (declared by {}), got {}", name,
                                   range_words(p), algorithm_of(robot), v));
    }
    values.value[id] = v;
  }
  return values;
}

void apply_param_override(RobotSpec& robot, std::string_view text) {
  const size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError("--param", 0, 0,
                     fmt::format("expected NAME=VALUE, got '{}' (the parameters of {}: see "
                                 "`hribench algorithms`)",
                                 text, algorithm_of(robot)));
  }
  const std::string_view name = text.substr(0, eq), value = text.substr(eq + 1);
  const std::vector<ParamInfo> infos = algorithm_param_info(robot.algorithm);
  const ParamInfo* p = find_info(infos, name);
  if (p == nullptr) {
    const std::vector<std::string_view> names = names_of(infos);
    throw InputError("--param", 0, 0,
                     fmt::format("unknown parameter '{}' of {} {}", name, algorithm_of(robot),
                                 expected_list(name, names)));
  }
  std::string why;
  const std::optional<int32_t> v = value_from_text(*p, robot, value, &why);
  if (!v) throw InputError("--param", 0, 0, why);
  robot.params[p->name] = *v;
}

std::vector<std::string> switch_algorithm(RobotSpec& robot, controller::AlgorithmId algorithm) {
  robot.algorithm = algorithm;
  const std::vector<ParamInfo> infos = algorithm_param_info(algorithm);
  std::vector<std::string> dropped;
  std::erase_if(robot.params, [&](const auto& p) {
    if (find_info(infos, p.first) != nullptr) return false;
    dropped.push_back(p.first);
    return true;
  });
  return dropped;
}

bool RobotSpec::operator==(const RobotSpec& o) const {
  if (start != o.start || heading_deg != o.heading_deg || algorithm != o.algorithm) return false;
  // resolved: a value set to its default equals one left out
  std::map<std::string, int32_t, std::less<>> a, b;
  for (const auto& p : algorithm_param_info(algorithm)) a[p.name] = b[p.name] = p.default_value;
  for (const auto& [k, v] : params) a[k] = v;
  for (const auto& [k, v] : o.params) b[k] = v;
  return a == b;
}

}  // namespace hribench::core
