#include "human_yaml.h"

#include <fmt/format.h>

namespace hribench::core {
namespace {

/// The value under `key` in map `m`, or an undefined node.
YAML::Node child(const YAML::Node& m, const char* key) {
  if (!m.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = m.begin(); it != m.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

}  // namespace

void check_person(const StrictReader& r, const YamlValue& v, sim::HumanSpec& person) {
  const bool scripted = person.model == sim::HumanModelKind::kScripted;
  if (scripted) {
    // a scripted leg has no model to choose its speed
    const YAML::Node path = child(v.node, "path");
    for (size_t i = 0; i < person.path.size(); ++i) {
      const sim::Leg& leg = person.path[i];
      if (!leg.is_wait && leg.speed_mps == 0.0) {
        r.fail(path[i],
               "missing required key 'speed_mps' in a path leg (a scripted person's "
               "go legs need it; reactive models walk at desired_speed_mps)");
      }
    }
  }
  if (person.behavior != sim::Behavior::kRegular &&
      person.model != sim::HumanModelKind::kSocialForce) {
    r.fail(child(v.node, "behavior"),
           fmt::format("behavior '{}' needs model: social-force (this person is {})",
                       kBehaviorNames[static_cast<size_t>(person.behavior)],
                       kHumanModelNames[static_cast<size_t>(person.model)]));
  }
  if (person.model == sim::HumanModelKind::kOrca && !child(v.node, "desired_speed_mps")) {
    person.desired_speed_mps = 1.0;  // CrowdNav's v_pref
  }
}

}  // namespace hribench::core
