#include "hribench/core/ssm_yaml.h"

namespace hribench::core {
namespace {

/// One key of the section: the member it sets and its valid range (docs/scenarios.md
/// lists the same).
struct SsmKey {
  std::string_view key;
  double SsmSpec::*member;
  Range range;
};

const SsmKey kSsmKeys[] = {
    {"human_speed_mps", &SsmSpec::human_speed_mps, positive_up_to(10.0)},
    {"human_speed_near_mps", &SsmSpec::human_speed_near_mps, positive_up_to(10.0)},
    {"near_distance_m", &SsmSpec::near_distance_m, closed(0.0, 10.0)},
    {"added_reaction_time_s", &SsmSpec::added_reaction_time_s, closed(0.0, 10.0)},
    {"added_stopping_time_s", &SsmSpec::added_stopping_time_s, closed(0.0, 10.0)},
    {"intrusion_distance_m", &SsmSpec::intrusion_distance_m, closed(0.0, 5.0)},
    {"position_uncertainty_m", &SsmSpec::position_uncertainty_m, closed(0.0, 5.0)},
};

}  // namespace

std::vector<std::string_view> ssm_keys() {
  std::vector<std::string_view> keys;
  for (const SsmKey& k : kSsmKeys) keys.push_back(k.key);
  return keys;
}

SsmSpec read_ssm(const StrictReader& reader, const YamlValue& v) {
  const std::vector<std::string_view> keys = ssm_keys();
  const YamlEntries e = reader.entries(v, "ssm", keys);
  SsmSpec spec;
  for (const SsmKey& k : kSsmKeys) {
    if (const YamlEntry* entry = e.find(k.key))
      spec.*k.member = reader.number(entry->value, k.range);
  }
  return spec;
}

YAML::Node ssm_to_yaml(const SsmSpec& spec) {
  YAML::Node map(YAML::NodeType::Map);
  for (const SsmKey& k : kSsmKeys)
    map[std::string(k.key)] = YAML::Node(format_number(spec.*k.member));
  return map;
}

}  // namespace hribench::core
