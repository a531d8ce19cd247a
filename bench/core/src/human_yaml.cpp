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

constexpr std::string_view kSpreadKinds[] = {"normal", "uniform"};
constexpr std::string_view kNormalKeys[] = {"mean", "std", "min", "max"};

/// A number of a spread, named "KEY.normal.mean" in messages.
double spread_number(const StrictReader& r, const YamlEntries& e, std::string_view key,
                     const std::string& name, const Range& range, const char* what) {
  const YamlEntry* entry = e.find(key);
  if (entry == nullptr) r.fail_missing(e, key, what);
  YamlValue v = entry->value;
  v.name = name;
  return r.number(v, range);
}

YAML::Node number_node(double v) {
  return YAML::Node(format_number(v));
}

}  // namespace

void read_drawn(const StrictReader& r, const YamlValue& v, const Range& range, double& value,
                sim::Spread& spread) {
  spread = {};
  if (!v.node.IsMap()) {
    value = r.number(v, range);
    return;
  }
  const YamlEntries kind = r.entries(v, ("the distribution of " + v.name).c_str(), kSpreadKinds);
  if (kind.items.size() != 1) {
    r.fail(kind.map, fmt::format("{} takes a number, {{normal: {{mean, std, min, max}}}} or "
                                 "{{uniform: [lo, hi]}}, got {}",
                                 v.name, describe(v.node)));
  }
  const YamlEntry& e = kind.items[0];
  if (e.key == "normal") {
    const std::string what = "the normal distribution of " + v.name;
    const YamlEntries n = r.entries(e.value, what.c_str(), kNormalKeys);
    const std::string prefix = v.name + ".normal.";
    spread.kind = sim::Spread::Kind::kNormal;
    spread.mean = spread_number(r, n, "mean", prefix + "mean", range, what.c_str());
    spread.sd =
        spread_number(r, n, "std", prefix + "std", closed(0.0, kMaxMagnitude), what.c_str());
    spread.lo = spread_number(r, n, "min", prefix + "min", range, what.c_str());
    spread.hi = spread_number(r, n, "max", prefix + "max", range, what.c_str());
    if (!(spread.lo <= spread.mean && spread.mean <= spread.hi)) {
      r.fail(n.map, fmt::format("{}: needs min <= mean <= max, got min {}, mean {}, max {}", what,
                                format_number(spread.lo), format_number(spread.mean),
                                format_number(spread.hi)));
    }
    value = spread.mean;
    return;
  }
  const YAML::Node& list = e.value.node;
  if (!list.IsSequence() || list.size() != 2) {
    r.fail(e.value.where(), fmt::format("{}.uniform must be a list of 2 numbers [lo, hi], got {}",
                                        v.name, describe(list)));
  }
  spread.kind = sim::Spread::Kind::kUniform;
  spread.lo = r.number({list[0], list[0], v.name + ".uniform[0]"}, range);
  spread.hi = r.number({list[1], list[1], v.name + ".uniform[1]"}, range);
  if (spread.hi < spread.lo) {
    r.fail(list, fmt::format("{}.uniform needs lo <= hi, got [{}, {}]", v.name,
                             format_number(spread.lo), format_number(spread.hi)));
  }
  value = 0.5 * (spread.lo + spread.hi);
}

YAML::Node drawn_to_yaml(double value, const sim::Spread& spread) {
  YAML::Node out;
  switch (spread.kind) {
    case sim::Spread::Kind::kNormal: {
      YAML::Node n(YAML::NodeType::Map);
      n["mean"] = number_node(spread.mean);
      n["std"] = number_node(spread.sd);
      n["min"] = number_node(spread.lo);
      n["max"] = number_node(spread.hi);
      n.SetStyle(YAML::EmitterStyle::Flow);
      out["normal"] = n;
      out.SetStyle(YAML::EmitterStyle::Flow);
      return out;
    }
    case sim::Spread::Kind::kUniform: {
      YAML::Node n(YAML::NodeType::Sequence);
      n.push_back(number_node(spread.lo));
      n.push_back(number_node(spread.hi));
      n.SetStyle(YAML::EmitterStyle::Flow);
      out["uniform"] = n;
      out.SetStyle(YAML::EmitterStyle::Flow);
      return out;
    }
    default:
      return number_node(value);
  }
}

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
