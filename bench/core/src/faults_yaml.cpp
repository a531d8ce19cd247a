// The `faults:` list of a scenario. One table says which keys each (target, type) takes,
// with its member, valid range and whether it is required; the same table drives reading,
// the unknown-key check and writing.
#include "hribench/core/faults_yaml.h"

#include <cmath>
#include <span>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace hribench::core {
namespace {

/// One parameter key of a fault type.
struct Param {
  const char* key;
  double FaultSpec::*member;
  Range range;
  bool required;
};

/// The keys a (target, type) takes besides target and type.
struct Kind {
  FaultTarget target;
  FaultType type;
  std::span<const Param> params;
};

constexpr Range kWindowStart = closed(0.0, 3600.0);
constexpr Range kWindowEnd = positive_up_to(3600.0);
constexpr Range kProb = closed(0.0, 1.0);

constexpr Param kWindow[] = {
    {"from_s", &FaultSpec::from_s, kWindowStart, false},
    {"until_s", &FaultSpec::until_s, kWindowEnd, false},
};
constexpr Param kBias[] = {
    {"from_s", &FaultSpec::from_s, kWindowStart, false},
    {"until_s", &FaultSpec::until_s, kWindowEnd, false},
    {"offset_m", &FaultSpec::offset_m, closed(-4.0, 4.0), false},
    {"scale", &FaultSpec::scale, closed(0.0, 10.0), false},
};
constexpr Param kIntermittent[] = {
    {"from_s", &FaultSpec::from_s, kWindowStart, false},
    {"until_s", &FaultSpec::until_s, kWindowEnd, false},
    {"drop_prob", &FaultSpec::prob, kProb, true},
};
constexpr Param kGhost[] = {
    {"from_s", &FaultSpec::from_s, kWindowStart, false},
    {"until_s", &FaultSpec::until_s, kWindowEnd, false},
    {"range_m", &FaultSpec::range_m, positive_up_to(100.0), true},
    {"prob", &FaultSpec::prob, kProb, true},
};
constexpr Param kProbOnly[] = {
    {"from_s", &FaultSpec::from_s, kWindowStart, false},
    {"until_s", &FaultSpec::until_s, kWindowEnd, false},
    {"prob", &FaultSpec::prob, kProb, true},
};
constexpr Param kSpecular[] = {
    {"from_s", &FaultSpec::from_s, kWindowStart, false},
    {"until_s", &FaultSpec::until_s, kWindowEnd, false},
    {"prob", &FaultSpec::prob, kProb, true},
    {"grazing_deg", &FaultSpec::grazing_deg, closed(0.0, 90.0), false},
};
constexpr Param kWeak[] = {
    {"from_s", &FaultSpec::from_s, kWindowStart, false},
    {"until_s", &FaultSpec::until_s, kWindowEnd, false},
    {"factor", &FaultSpec::factor, closed(0.0, 1.0), true},
};
constexpr Param kSlow[] = {
    {"from_s", &FaultSpec::from_s, kWindowStart, false},
    {"until_s", &FaultSpec::until_s, kWindowEnd, false},
    {"deg_per_s", &FaultSpec::deg_per_s, positive_up_to(100000.0), true},
};
constexpr Param kReset[] = {
    {"at_s", &FaultSpec::at_s, kWindowStart, true},
};
constexpr Param kMcuStall[] = {
    {"at_s", &FaultSpec::at_s, kWindowStart, true},
    {"for_ms", &FaultSpec::for_ms, positive_up_to(3.6e6), true},
};
constexpr Param kDelay[] = {
    {"from_s", &FaultSpec::from_s, kWindowStart, false},
    {"until_s", &FaultSpec::until_s, kWindowEnd, false},
    {"delay_ms", &FaultSpec::delay_ms, closed(0.0, 10000.0), true},
};

using T = FaultTarget;
using Y = FaultType;
const Kind kKinds[] = {
    {T::kSonar, Y::kOff, kWindow},
    {T::kSonar, Y::kStuck, kWindow},
    {T::kSonar, Y::kMaxRange, kWindow},
    {T::kSonar, Y::kBias, kBias},
    {T::kSonar, Y::kIntermittent, kIntermittent},
    {T::kSonar, Y::kGhost, kGhost},
    {T::kSonar, Y::kCrosstalk, kProbOnly},
    {T::kSonar, Y::kSpecular, kSpecular},
    {T::kMotor, Y::kOff, kWindow},
    {T::kMotor, Y::kStall, kWindow},
    {T::kMotor, Y::kWeak, kWeak},
    {T::kMotor, Y::kReversed, kWindow},
    {T::kServo, Y::kJam, kWindow},
    {T::kServo, Y::kSlow, kSlow},
    {T::kMcu, Y::kReset, kReset},
    {T::kMcu, Y::kStall, kMcuStall},
    {T::kSerial, Y::kLoss, kProbOnly},
    {T::kSerial, Y::kDelay, kDelay},
};

const Kind* find_kind(FaultTarget target, FaultType type) {
  for (const Kind& k : kKinds) {
    if (k.target == target && k.type == type) return &k;
  }
  return nullptr;
}

/// The value under `key` of a map node, if any.
std::optional<YAML::Node> child(const YAML::Node& map, std::string_view key) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return std::nullopt;
}

constexpr const char* kTargetHelp =
    "sonar[1]..sonar[6], sonar[*], motor[1]..motor[3], servo[1], servo[2], mcu or serial";

/// Reads "sonar[3]" into target and 0-based index; false when it is not a target.
bool parse_target(const std::string& text, FaultSpec& out) {
  struct Part {
    const char* name;
    FaultTarget target;
    int count;  // 0: no index
  };
  constexpr Part kParts[] = {{"sonar", T::kSonar, controller::kNumSensors},
                             {"motor", T::kMotor, controller::kNumWheels},
                             {"servo", T::kServo, 2},
                             {"mcu", T::kMcu, 0},
                             {"serial", T::kSerial, 0}};
  for (const Part& p : kParts) {
    const std::string name = p.name;
    if (text.rfind(name, 0) != 0) continue;
    const std::string rest = text.substr(name.size());
    out.target = p.target;
    out.index = -1;
    if (p.count == 0) return rest.empty();
    if (rest == "[*]") return p.target == T::kSonar;
    if (rest.size() != 3 || rest[0] != '[' || rest[2] != ']') return false;
    const int k = rest[1] - '0';
    if (k < 1 || k > p.count) return false;
    out.index = k - 1;
    return true;
  }
  return false;
}

}  // namespace

std::string fault_target_text(const FaultSpec& f) {
  std::string name = fault_target_name(f.target);
  if (f.target == T::kSonar || f.target == T::kMotor || f.target == T::kServo) {
    name += f.index < 0 ? "[*]" : fmt::format("[{}]", f.index + 1);
  }
  return name;
}

namespace {

FaultSpec read_fault(const StrictReader& r, const YamlValue& v) {
  const YAML::Node& node = v.node;
  if (!node.IsMap()) {
    r.fail(v.where(), fmt::format("{} must be a map with target and type (e.g. {{target: "
                                  "\"sonar[1]\", type: off}}), got {}",
                                  v.name, describe(node)));
  }
  FaultSpec f;
  // the target and type decide which other keys the fault takes
  const std::optional<YAML::Node> target = child(node, "target");
  if (!target) r.fail(node, fmt::format("missing required key 'target' in {}", v.name));
  const std::string& target_name = r.scalar({*target, *target, "target"}, "a string");
  if (!parse_target(target_name, f)) {
    r.fail(*target, fmt::format("target must be {}, got '{}'", kTargetHelp, target_name));
  }
  std::vector<std::string> type_names;
  for (const Kind& k : kKinds) {
    if (k.target == f.target) type_names.push_back(fault_type_name(k.type));
  }
  const std::vector<std::string_view> type_views(type_names.begin(), type_names.end());
  const std::optional<YAML::Node> type = child(node, "type");
  if (!type) {
    r.fail(node, fmt::format("missing required key 'type' in {} (a {} fault is one of: {})", v.name,
                             fault_target_name(f.target), fmt::join(type_names, ", ")));
  }
  const size_t t = r.choose({*type, *type, "type"}, type_views, "type");
  const Kind* kind = nullptr;
  for (const Kind& k : kKinds) {
    if (k.target == f.target && type_names[t] == fault_type_name(k.type)) kind = &k;
  }
  f.type = kind->type;

  std::vector<std::string_view> keys = {"target", "type"};
  for (const Param& p : kind->params) keys.push_back(p.key);
  const std::string what =
      fmt::format("a {} {} fault", fault_target_name(f.target), fault_type_name(f.type));
  const YamlEntries e = r.entries(v, what.c_str(), keys);
  for (const Param& p : kind->params) {
    if (const YamlEntry* entry = e.find(p.key)) {
      f.*p.member = r.number(entry->value, p.range);
    } else if (p.required) {
      r.fail_missing(e, p.key, what.c_str());
    }
  }
  if (!(f.from_s < f.until_s)) {
    const YamlEntry* until = e.find("until_s");
    r.fail(until != nullptr ? until->value.where() : node,
           fmt::format("until_s ({}) must be after from_s ({})", format_number(f.until_s),
                       format_number(f.from_s)));
  }
  return f;
}

}  // namespace

std::vector<FaultSpec> read_faults(const StrictReader& reader, const YamlValue& value) {
  std::vector<FaultSpec> out;
  if (value.node.IsNull()) return out;
  if (!value.node.IsSequence()) {
    reader.fail(value.where(), fmt::format("{} must be a list of faults, got {}", value.name,
                                           describe(value.node)));
  }
  for (size_t i = 0; i < value.node.size(); ++i) {
    const YAML::Node item = value.node[i];
    out.push_back(read_fault(reader, {item, item, fmt::format("{}[{}]", value.name, i)}));
  }
  return out;
}

void check_faults(const StrictReader& reader, const YAML::Node& faults_node,
                  const std::vector<FaultSpec>& faults, double duration_s) {
  for (size_t i = 0; i < faults.size(); ++i) {
    const FaultSpec& f = faults[i];
    const bool mcu = f.target == T::kMcu;
    const double start_s = mcu ? f.at_s : f.from_s;
    if (start_s < duration_s) continue;
    const YAML::Node item = faults_node.IsSequence() ? faults_node[i] : faults_node;
    const char* key = mcu ? "at_s" : "from_s";
    const std::optional<YAML::Node> at = item.IsMap() ? child(item, key) : std::nullopt;
    reader.fail(at.value_or(item),
                fmt::format("faults[{}] ({}) starts at {} = {} s, not before the run ends "
                            "(duration_s {} s): it would never act",
                            i, f.name(), key, format_number(start_s), format_number(duration_s)));
  }
}

std::vector<std::pair<std::string, double>> fault_parameters(const FaultSpec& f) {
  std::vector<std::pair<std::string, double>> out;
  for (const Param& p : find_kind(f.target, f.type)->params) out.emplace_back(p.key, f.*p.member);
  return out;
}

YAML::Node faults_to_yaml(const std::vector<FaultSpec>& faults) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const FaultSpec& f : faults) {
    YAML::Node n(YAML::NodeType::Map);
    n["target"] = fault_target_text(f);
    n["type"] = std::string(fault_type_name(f.type));
    n.SetStyle(YAML::EmitterStyle::Flow);
    for (const Param& p : find_kind(f.target, f.type)->params) {
      const double v = f.*p.member;
      // an open window end is left out, as the file may leave it out
      if (p.member == &FaultSpec::until_s && std::isinf(v)) continue;
      n[p.key] = format_number(v);
    }
    list.push_back(n);
  }
  return list;
}

}  // namespace hribench::core
