// Strict YAML scenario loader and writer.
//
// Every section is described once, by a table of fields (key, member, valid range,
// required); the same table drives reading, the unknown-key check, the messages and writing.
// Cross-field rules (min_range_m < max_range_m, free start positions, ...) follow the tables.
#include "hribench/core/scenario_yaml.h"

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "hribench/core/faults_yaml.h"
#include "hribench/core/plausible_ranges.h"
#include "hribench/core/robot_params.h"
#include "hribench/core/ssm_yaml.h"
#include "human_yaml.h"

namespace hribench::core {
namespace {

using Value = YamlValue;
using Entry = YamlEntry;
using Entries = YamlEntries;

template <class S>
class Field;

/// A struct's schema: how it is called in messages and its fields in schema order.
template <class S>
struct Section {
  const char* what;  ///< E.g. "a path leg", used as "unknown key 'x' in a path leg".
  std::span<const Field<S>> fields;
};

/// The scenario's reader: StrictReader plus the scenario's own types and field tables.
class Reader : public StrictReader {
 public:
  using StrictReader::StrictReader;

  /// Reads the fields of `section` present in `e` into `out`; a missing required one fails.
  template <class S>
  void read_entries(const Entries& e, const Section<S>& section, S& out) const;
  /// entries() and read_entries() for a struct that is exactly its table.
  template <class S>
  void read_fields(const Value& v, const Section<S>& section, S& out) const;

  void read(const Value& v, const Range& range, double& out) const { out = number(v, range); }
  void read(const Value& v, const Range&, uint64_t& out) const { out = count(v); }
  void read(const Value& v, const Range&, std::string& out) const { out = scalar(v, "a string"); }
  void read(const Value& v, const Range& range, sim::Vec2& out) const { out = point(v, range); }
  void read(const Value& v, const Range&, controller::AlgorithmId& out) const {
    out = algorithm(v);
  }
  void read(const Value& v, const Range&, bool& out) const {
    out = choose(v, kBoolNames, ("value of " + v.name).c_str()) == 1;
  }
  void read(const Value& v, const Range&, sim::HumanModelKind& out) const {
    out = static_cast<sim::HumanModelKind>(choose(v, kHumanModelNames, "model"));
  }
  void read(const Value& v, const Range&, sim::RobotAs& out) const {
    out = static_cast<sim::RobotAs>(choose(v, kRobotAsNames, "robot_as"));
  }
  void read(const Value& v, const Range&, sim::Behavior& out) const {
    out = static_cast<sim::Behavior>(choose(v, kBehaviorNames, "behavior"));
  }
  void read(const Value& v, const Range& range, sim::Leg& out) const;
  void read(const Value& v, const Range& range, sim::Box& out) const;
  void read(const Value& v, const Range& range, sim::HumanSpec& out) const;
  void read(const Value& v, const Range& range, RobotSpec& out) const;
  void read(const Value& v, const Range& range, sim::SonarSpec& out) const;
  void read(const Value& v, const Range& range, sim::PlatformSpec& out) const;
  void read(const Value& v, const Range& range, MetricsSpec& out) const;
  void read(const Value& v, const Range&, SsmSpec& out) const { out = read_ssm(*this, v); }
  void read(const Value& v, const Range&, std::vector<FaultSpec>& out) const {
    out = read_faults(*this, v);
  }
  /// A list of items; null reads as empty.
  template <class T>
  void read(const Value& v, const Range& range, std::vector<T>& out) const;
};

YAML::Node to_node(double v);
YAML::Node to_node(uint64_t v);
YAML::Node to_node(const std::string& v);
YAML::Node to_node(const sim::Vec2& v);
YAML::Node to_node(controller::AlgorithmId v);
YAML::Node to_node(bool v) {
  return YAML::Node(std::string(kBoolNames[v ? 1 : 0]));
}
YAML::Node to_node(sim::HumanModelKind v) {
  return YAML::Node(std::string(kHumanModelNames[static_cast<size_t>(v)]));
}
YAML::Node to_node(sim::RobotAs v) {
  return YAML::Node(std::string(kRobotAsNames[static_cast<size_t>(v)]));
}
YAML::Node to_node(sim::Behavior v) {
  return YAML::Node(std::string(kBehaviorNames[static_cast<size_t>(v)]));
}
YAML::Node to_node(const sim::Leg& v);
YAML::Node to_node(const sim::Box& v);
YAML::Node to_node(const sim::HumanSpec& v);
YAML::Node to_node(const RobotSpec& v);
YAML::Node to_node(const sim::SonarSpec& v);
YAML::Node to_node(const sim::PlatformSpec& v);
YAML::Node to_node(const MetricsSpec& v);
YAML::Node to_node(const SsmSpec& v) {
  return ssm_to_yaml(v);
}
YAML::Node to_node(const std::vector<FaultSpec>& v) {
  return faults_to_yaml(v);
}
template <class T>
YAML::Node to_node(const std::vector<T>& v);

/// The class of a pointer to member.
template <class M>
struct MemberOf;
template <class C, class T>
struct MemberOf<T C::*> {
  using Class = C;
};

/// One key of a section: the member it fills, its valid range (numbers only), whether it
/// must be present, and how to read and write it.
template <class S>
class Field {
 public:
  using ReadFn = void (*)(const Reader&, const Value&, const Range&, S&);
  using WriteFn = YAML::Node (*)(const S&);

  constexpr Field(const char* key, Range range, bool required, ReadFn read, WriteFn write)
      : key_(key), range_(range), required_(required), read_(read), write_(write) {}

  std::string_view key() const { return key_; }
  const Range& range() const { return range_; }
  bool required() const { return required_; }
  void read(const Reader& r, const Value& v, S& out) const { read_(r, v, range_, out); }
  YAML::Node write(const S& s) const { return write_(s); }

 private:
  const char* key_;
  Range range_;
  bool required_;
  ReadFn read_;
  WriteFn write_;
};

enum Presence : bool { kOptional = false, kRequired = true };

/// The field for member M under `key`.
template <auto M>
constexpr Field<typename MemberOf<decltype(M)>::Class> field(const char* key,
                                                             Range range = kAnyFinite,
                                                             Presence presence = kOptional) {
  using S = typename MemberOf<decltype(M)>::Class;
  return Field<S>(
      key, range, presence,
      [](const Reader& r, const Value& v, const Range& rg, S& s) { r.read(v, rg, s.*M); },
      [](const S& s) { return to_node(s.*M); });
}

/// The field of a person's number that may be drawn per run (human_yaml.h, read_drawn):
/// member M holds the number, D its spread.
template <auto M, auto D>
constexpr Field<sim::HumanSpec> drawn_field(const char* key, Range range) {
  return Field<sim::HumanSpec>(
      key, range, kOptional,
      [](const Reader& r, const Value& v, const Range& rg, sim::HumanSpec& s) {
        read_drawn(r, v, rg, s.*M, s.*D);
      },
      [](const sim::HumanSpec& s) { return drawn_to_yaml(s.*M, s.*D); });
}

// The schema. Every number has its plausible range (core/plausible_ranges.h: what is
// physically impossible or outside the model, with the reason); docs/scenarios.md lists
// the same ranges.

const Field<RobotSpec> kRobotFields[] = {
    field<&RobotSpec::start>("start", plausible::kCoordinateM, kRequired),
    field<&RobotSpec::heading_deg>("heading_deg", plausible::kHeadingDeg),
    field<&RobotSpec::algorithm>("algorithm", kAnyFinite, kRequired),
    // then the algorithm's declared parameters: `params:` and the old spellings of the
    // paper's (robot_params.h), read once the algorithm is known
};

const Field<MetricsSpec> kMetricsFields[] = {
    field<&MetricsSpec::safe_distance_m>("safe_distance_m", plausible::kSafeDistanceM),
};

const Field<sim::Leg> kGoLegFields[] = {
    field<&sim::Leg::target>("go", plausible::kCoordinateM, kRequired),
    // required for scripted people (check_person), optional for reactive ones
    field<&sim::Leg::speed_mps>("speed_mps", plausible::kWalkSpeedMps),
};
const Field<sim::Leg> kWaitLegFields[] = {
    field<&sim::Leg::wait_s>("wait_s", plausible::kWaitS, kRequired),
};
constexpr std::string_view kLegKeys[] = {"go", "speed_mps", "wait_s"};
constexpr const char* kLegWhat = "a path leg";

const Field<sim::HumanSpec> kHumanFields[] = {
    field<&sim::HumanSpec::start>("start", plausible::kCoordinateM, kRequired),
    field<&sim::HumanSpec::radius_m>("radius_m", plausible::kBodyRadiusM),
    field<&sim::HumanSpec::path>("path"),
    field<&sim::HumanSpec::model>("model"),
    drawn_field<&sim::HumanSpec::desired_speed_mps, &sim::HumanSpec::desired_speed_spread>(
        "desired_speed_mps", positive_up_to(5.0)),
    field<&sim::HumanSpec::robot_as>("robot_as"),
    field<&sim::HumanSpec::behavior>("behavior"),
    drawn_field<&sim::HumanSpec::behavior_dist_m, &sim::HumanSpec::behavior_dist_spread>(
        "behavior_dist_m", closed(0.0, 20.0)),
    drawn_field<&sim::HumanSpec::behavior_duration_s, &sim::HumanSpec::behavior_duration_spread>(
        "behavior_duration_s", positive_up_to(3600.0)),
    field<&sim::HumanSpec::behavior_once>("behavior_once"),
};

const Field<sim::SonarSpec> kSonarFields[] = {
    field<&sim::SonarSpec::ring_radius_m>("ring_radius_m", plausible::kRingRadiusM),
    field<&sim::SonarSpec::cone_deg>("cone_deg", plausible::kConeDeg),
    field<&sim::SonarSpec::min_range_m>("min_range_m", plausible::kMinRangeM),
    field<&sim::SonarSpec::max_range_m>("max_range_m", plausible::kMaxRangeM),
    field<&sim::SonarSpec::resolution_m>("resolution_m", plausible::kResolutionM),
    field<&sim::SonarSpec::temperature_c>("temperature_c", plausible::kTemperatureC),
    field<&sim::SonarSpec::noise_sd_m>("noise_sd_m", plausible::kNoiseSdM),
    field<&sim::SonarSpec::dropout_prob>("dropout_prob", plausible::kProbability),
    field<&sim::SonarSpec::no_echo_s>("no_echo_s", plausible::kNoEchoS),
    field<&sim::SonarSpec::trigger_s>("trigger_s", plausible::kTriggerS),
    field<&sim::SonarSpec::burst_s>("burst_s", plausible::kBurstS),
};

const Field<sim::PlatformSpec> kPlatformFields[] = {
    field<&sim::PlatformSpec::base_radius_m>("base_radius_m", plausible::kBaseRadiusM),
    field<&sim::PlatformSpec::wheel_radius_m>("wheel_radius_m", plausible::kWheelRadiusM),
    field<&sim::PlatformSpec::top_speed_mps>("top_speed_mps", plausible::kTopSpeedMps),
    field<&sim::PlatformSpec::spin_up_tau_s>("spin_up_tau_s", plausible::kMotorTauS),
    field<&sim::PlatformSpec::spin_down_tau_s>("spin_down_tau_s", plausible::kMotorTauS),
    field<&sim::PlatformSpec::motor_deadband_pct>("motor_deadband_pct",
                                                  plausible::kMotorDeadbandPct),
    field<&sim::PlatformSpec::arm_length_m>("arm_length_m", plausible::kArmLengthM),
    field<&sim::PlatformSpec::footprint_radius_m>("footprint_radius_m", plausible::kArmLengthM),
    field<&sim::PlatformSpec::servo_speed_dps>("servo_speed_dps", plausible::kServoSpeedDps),
};

const Field<Scenario> kScenarioFields[] = {
    field<&Scenario::name>("name", kAnyFinite, kRequired),
    field<&Scenario::duration_s>("duration_s", plausible::kDurationS, kRequired),
    field<&Scenario::seed>("seed"),
    field<&Scenario::log_period_s>("log_period_s", plausible::kLogPeriodS),
    field<&Scenario::people_rate_hz>("people_rate_hz", plausible::kPeopleRateHz),
    field<&Scenario::robot>("robot", kAnyFinite, kRequired),
    field<&Scenario::humans>("humans", kAnyFinite, kRequired),
    field<&Scenario::obstacles>("obstacles"),
    field<&Scenario::sensors>("sensors"),
    field<&Scenario::platform>("platform"),
    field<&Scenario::ssm>("ssm"),
    field<&Scenario::metrics>("metrics"),
    field<&Scenario::faults>("faults"),
};

const Section<RobotSpec> kRobot{"robot", kRobotFields};
const Section<sim::Leg> kGoLeg{kLegWhat, kGoLegFields};
const Section<sim::Leg> kWaitLeg{kLegWhat, kWaitLegFields};
const Section<sim::HumanSpec> kHuman{"a person", kHumanFields};
const Section<sim::SonarSpec> kSonar{"sensors", kSonarFields};
const Section<sim::PlatformSpec> kPlatform{"platform", kPlatformFields};
const Section<MetricsSpec> kMetrics{"metrics", kMetricsFields};
const Section<Scenario> kScenario{"the scenario", kScenarioFields};

template <class S>
std::vector<std::string_view> keys_of(const Section<S>& section) {
  std::vector<std::string_view> keys;
  for (const auto& f : section.fields) keys.push_back(f.key());
  return keys;
}

/// The keys of `section` that have a plausible range, under the name `name`.
template <class S>
void add_key_ranges(const char* name, const Section<S>& section, std::vector<KeyRange>* out) {
  for (const auto& f : section.fields) {
    if (f.range().why != nullptr) out->push_back({name, std::string(f.key()), f.range()});
  }
}

template <class S>
YAML::Node write_fields(const Section<S>& section, const S& s) {
  YAML::Node map(YAML::NodeType::Map);
  for (const auto& f : section.fields) map[std::string(f.key())] = f.write(s);
  return map;
}

// --- reading --------------------------------------------------------------------------

template <class S>
void Reader::read_entries(const Entries& e, const Section<S>& section, S& out) const {
  for (const auto& f : section.fields) {
    if (const Entry* entry = e.find(f.key())) {
      f.read(*this, entry->value, out);
    } else if (f.required()) {
      fail_missing(e, f.key(), section.what);
    }
  }
}

template <class S>
void Reader::read_fields(const Value& v, const Section<S>& section, S& out) const {
  const std::vector<std::string_view> keys = keys_of(section);
  read_entries(entries(v, section.what, keys), section, out);
}

void Reader::read(const Value& v, const Range&, sim::Leg& out) const {
  // a leg is exactly {go, speed_mps} or {wait_s}
  const Entries e = entries(v, kLegWhat, kLegKeys);
  const Entry* go = e.find("go");
  const Entry* speed = e.find("speed_mps");
  const Entry* wait = e.find("wait_s");
  if (wait != nullptr && (go != nullptr || speed != nullptr)) {
    fail((go != nullptr ? go : speed)->value.key,
         "a path leg is either {go, speed_mps} or {wait_s}, not both");
  }
  if (wait == nullptr && go == nullptr) {
    fail(e.map, speed != nullptr
                    ? "missing required key 'go' in a path leg (speed_mps goes with go)"
                    : "a path leg needs either go and speed_mps, or wait_s");
  }
  out = sim::Leg{};
  out.is_wait = wait != nullptr;
  read_entries(e, out.is_wait ? kWaitLeg : kGoLeg, out);
}

void Reader::read(const Value& v, const Range&, sim::Box& out) const {
  constexpr std::string_view kKeys[] = {"box"};
  const Entries e = entries(v, "an obstacle", kKeys);
  const Entry* box = e.find("box");
  if (box == nullptr) fail(e.map, "missing required key 'box' in an obstacle");
  const Value& b = box->value;
  if (!b.node.IsSequence() || b.node.size() != 2) {
    fail(b.where(), fmt::format("box must be a list of 2 corners [[xmin, ymin], [xmax, ymax]], "
                                "got {}",
                                describe(b.node)));
  }
  const YAML::Node lo = b.node[0], hi = b.node[1];
  read({lo, lo, "box[0]"}, plausible::kCoordinateM, out.min);
  read({hi, hi, "box[1]"}, plausible::kCoordinateM, out.max);
  for (int i = 0; i < 2; ++i) {
    if (!(out.min[i] < out.max[i])) {
      const char* axis = i == 0 ? "x" : "y";
      fail(b.node, fmt::format("box needs {0}min < {0}max, got {0}min {1} and {0}max {2}", axis,
                               format_number(out.min[i]), format_number(out.max[i])));
    }
  }
}

void Reader::read(const Value& v, const Range&, sim::HumanSpec& out) const {
  read_fields(v, kHuman, out);
  check_person(*this, v, out);  // human_yaml.cpp
}
void Reader::read(const Value& v, const Range&, RobotSpec& out) const {
  std::vector<std::string_view> keys = keys_of(kRobot);
  for (const auto key : robot_param_keys()) keys.push_back(key);
  const Entries e = entries(v, kRobot.what, keys);
  read_entries(e, kRobot, out);
  read_robot_params(*this, e, out);
}
void Reader::read(const Value& v, const Range&, MetricsSpec& out) const {
  read_fields(v, kMetrics, out);
}
void Reader::read(const Value& v, const Range&, sim::SonarSpec& out) const {
  read_fields(v, kSonar, out);
}
void Reader::read(const Value& v, const Range&, sim::PlatformSpec& out) const {
  read_fields(v, kPlatform, out);
}

template <class T>
void Reader::read(const Value& v, const Range& range, std::vector<T>& out) const {
  out.clear();
  if (v.node.IsNull()) return;
  if (!v.node.IsSequence())
    fail(v.where(), fmt::format("{} must be a list, got {}", v.name, describe(v.node)));
  for (size_t i = 0; i < v.node.size(); ++i) {
    const YAML::Node item = v.node[i];
    read({item, item, fmt::format("{}[{}]", v.name, i)}, range, out.emplace_back());
  }
}

// --- writing --------------------------------------------------------------------------

YAML::Node to_node(double v) {
  return YAML::Node(format_number(v));
}
YAML::Node to_node(uint64_t v) {
  return YAML::Node(fmt::format("{}", v));
}
YAML::Node to_node(const std::string& v) {
  return YAML::Node(v);
}
YAML::Node to_node(const sim::Vec2& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.push_back(to_node(v.x()));
  n.push_back(to_node(v.y()));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}
YAML::Node to_node(controller::AlgorithmId v) {
  return YAML::Node(std::string(controller::algorithm_name(v)));
}
YAML::Node to_node(const sim::Leg& v) {
  YAML::Node n = write_fields(v.is_wait ? kWaitLeg : kGoLeg, v);
  if (!v.is_wait && v.speed_mps == 0.0) n.remove("speed_mps");  // a reactive person's leg
  return n;
}
YAML::Node to_node(const sim::Box& v) {
  YAML::Node corners(YAML::NodeType::Sequence);
  corners.push_back(to_node(v.min));
  corners.push_back(to_node(v.max));
  corners.SetStyle(YAML::EmitterStyle::Flow);
  YAML::Node n(YAML::NodeType::Map);
  n["box"] = corners;
  return n;
}
YAML::Node to_node(const sim::HumanSpec& v) {
  return write_fields(kHuman, v);
}
YAML::Node to_node(const RobotSpec& v) {
  YAML::Node map = write_fields(kRobot, v);
  write_robot_params(v, ParamSpelling::kAliases, map);
  return map;
}
YAML::Node to_node(const MetricsSpec& v) {
  return write_fields(kMetrics, v);
}
YAML::Node to_node(const sim::SonarSpec& v) {
  return write_fields(kSonar, v);
}
YAML::Node to_node(const sim::PlatformSpec& v) {
  return write_fields(kPlatform, v);
}
template <class T>
YAML::Node to_node(const std::vector<T>& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& item : v) n.push_back(to_node(item));
  return n;
}

// --- rules across fields --------------------------------------------------------------

// Cross-field errors point into the document by key. yaml-cpp's Node::operator= rebinds the
// node it refers to (it would edit the document), so these helpers only copy-construct.

/// The value under `key` when `map` is a map holding it (its key when the value is null).
std::optional<YAML::Node> find(const YAML::Node& map, std::string_view key) {
  if (!map.IsMap()) return std::nullopt;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return it->second.IsNull() ? it->first : it->second;
    }
  }
  return std::nullopt;
}

/// The first of `keys` present in `section` of root; else the section; else the root.
YAML::Node locate(const YAML::Node& root, std::string_view section,
                  std::initializer_list<std::string_view> keys = {}) {
  const auto sec = find(root, section);
  if (!sec) return root;
  for (const auto key : keys) {
    if (auto n = find(*sec, key)) return *n;
  }
  return *sec;
}

std::string box_text(const sim::Box& b) {
  return fmt::format("[[{}, {}], [{}, {}]]", format_number(b.min.x()), format_number(b.min.y()),
                     format_number(b.max.x()), format_number(b.max.y()));
}

/// Fails, naming `who`, when a disc at c of radius r overlaps an obstacle.
void check_free(const Reader& r, const Scenario& s, const YAML::Node& root, const YAML::Node& at,
                const std::string& who, const sim::Vec2& c, double radius_m) {
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    if (!sim::disc_overlaps_box(s.obstacles[i], c, radius_m)) continue;
    const YAML::Node list = locate(root, "obstacles");
    const int line = list.IsSequence() ? list[i].Mark().line + 1 : 0;
    r.fail(at, fmt::format("{} starts inside obstacle {}{}: a disc of radius {} m at [{}, {}] "
                           "overlaps box {}",
                           who, i + 1, line > 0 ? fmt::format(" (line {})", line) : "",
                           format_number(radius_m), format_number(c.x()), format_number(c.y()),
                           box_text(s.obstacles[i])));
  }
}

void check_rules(const Reader& r, const YAML::Node& root, const Scenario& s) {
  r.check_name(locate(root, "name"), s.name);
  if (s.humans.empty()) r.fail(locate(root, "humans"), "humans must list at least one person");
  if (!(s.sensors.min_range_m < s.sensors.max_range_m)) {
    r.fail(locate(root, "sensors", {"max_range_m", "min_range_m"}),
           fmt::format("min_range_m ({}) must be less than max_range_m ({})",
                       format_number(s.sensors.min_range_m), format_number(s.sensors.max_range_m)));
  }
  if (s.platform.footprint_radius_m > s.platform.arm_length_m) {
    r.fail(locate(root, "platform", {"footprint_radius_m", "arm_length_m"}),
           fmt::format("footprint_radius_m ({}) must not exceed arm_length_m ({}): no tilt of "
                       "the arm could take its tip beyond the footprint",
                       format_number(s.platform.footprint_radius_m),
                       format_number(s.platform.arm_length_m)));
  }
  check_faults(r, locate(root, "faults"), s.faults, s.duration_s);
  // starts must be free of obstacles; people may overlap the robot (the run records contact)
  check_free(r, s, root, locate(root, "robot", {"start"}), "the robot", s.robot.start,
             s.platform.base_radius_m);
  const YAML::Node humans = locate(root, "humans");
  for (size_t i = 0; i < s.humans.size(); ++i) {
    const YAML::Node person = humans[i];
    check_free(r, s, root, find(person, "start").value_or(person), fmt::format("person {}", i + 1),
               s.humans[i].start, s.humans[i].radius_m);
  }
}

}  // namespace

Scenario parse_scenario(const YAML::Node& root, const std::string& source) {
  const Reader reader(source);
  if (!root.IsDefined() || root.IsNull()) reader.fail(root, "the scenario is empty");
  if (!root.IsMap())
    reader.fail(root, fmt::format("a scenario must be a map, got {}", describe(root)));
  Scenario s;
  try {
    reader.read_fields({root, root, "the scenario"}, kScenario, s);
    check_rules(reader, root, s);
  } catch (const YAML::Exception& e) {
    // yaml-cpp should not throw on a map we walk ourselves; keep its position if it does
    throw ScenarioError(source, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
  s.source = source;
  return s;
}

Scenario parse_scenario_text(const std::string& text, const std::string& source) {
  const std::optional<YAML::Node> doc = load_one_document(text, source, "scenario");
  if (!doc) throw ScenarioError(source, 0, 0, "the scenario is empty");
  return parse_scenario(*doc, source);
}

Scenario load_scenario_file(const std::string& path) {
  return parse_scenario_text(read_yaml_file(path, "scenario"), path);
}

std::vector<KeyRange> scenario_key_ranges() {
  std::vector<KeyRange> out;
  add_key_ranges("", kScenario, &out);
  add_key_ranges("robot", kRobot, &out);
  for (const ParamAlias& a : param_aliases()) {
    if (a.range.why != nullptr) out.push_back({"robot", std::string(a.key), a.range});
  }
  add_key_ranges("humans", kHuman, &out);
  add_key_ranges("path", kGoLeg, &out);
  add_key_ranges("path", kWaitLeg, &out);
  out.push_back({"obstacles", "box", plausible::kCoordinateM});
  add_key_ranges("sensors", kSonar, &out);
  add_key_ranges("platform", kPlatform, &out);
  add_key_ranges("metrics", kMetrics, &out);
  return out;
}

YAML::Node scenario_to_yaml(const Scenario& scenario, ParamSpelling spelling) {
  YAML::Node node = write_fields(kScenario, scenario);
  if (scenario.faults.empty()) node.remove("faults");  // a healthy robot's file is unchanged
  // scoring by the paper's 0.5 m is left unsaid, so files written before stay byte-equal
  if (scenario.metrics == MetricsSpec{}) node.remove("metrics");
  if (spelling == ParamSpelling::kCanonical) {
    YAML::Node robot = write_fields(kRobot, scenario.robot);
    write_robot_params(scenario.robot, spelling, robot);
    node["robot"] = robot;
  }
  return node;
}

std::string scenario_to_yaml_text(const Scenario& scenario) {
  YAML::Emitter out;
  out << scenario_to_yaml(scenario);
  return std::string(out.c_str()) + "\n";
}

}  // namespace hribench::core
