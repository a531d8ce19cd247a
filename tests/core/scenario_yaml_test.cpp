// Tests of the strict scenario loader: defaults, the schema's example, one case per error
// rule (file, line:column and a helpful word in the message) and the YAML round trip.
#include "hribench/core/scenario_yaml.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.h"

namespace hribench::core {
namespace {

using ::testing::HasSubstr;

constexpr const char* kSource = "scenarios/x.yaml";

// The schema's example (docs/scenarios.md). Error cases below edit one line of it and
// give positions in it: line numbers on the right, columns are 1-based.
constexpr const char* kFull = R"(name: head-on            # 1
duration_s: 20           # 2
seed: 1                  # 3
log_period_s: 0.01       # 4
robot:                   # 5
  start: [0.0, 0.0]      # 6
  heading_deg: 0         # 7
  algorithm: arm-first   # 8
  safe_distance_m: 0.5   # 9
  arm_mapping: geometric # 10
  arm_hold_s: 0.2        # 11
  base_hold_s: 0.5       # 12
humans:                  # 13
  - start: [2.0, 0.0]    # 14
    radius_m: 0.2        # 15
    path:                # 16
      - go: [0.6, 0.0]   # 17
        speed_mps: 0.5   # 18
      - wait_s: 2        # 19
obstacles:               # 20
  - box: [[-3.0, 2.9], [3.0, 3.0]]   # 21
sensors:                 # 22
  noise_sd_m: 0.0        # 23
  dropout_prob: 0.0      # 24
platform:                # 25
  top_speed_mps: 0.2045  # 26
)";

constexpr const char* kMinimal = R"(name: minimal
duration_s: 5
robot:
  start: [0, 0]
  algorithm: base-first
humans:
  - start: [1, 0]
)";

/// `text` with each `from` replaced once by its `to`; a `from` that is not there fails.
std::string edited(std::string text,
                   const std::vector<std::pair<std::string, std::string>>& edits) {
  for (const auto& [from, to] : edits) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "no '" << from << "' to edit";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

/// Every field of two scenarios, exactly (source aside).
void expect_same(Scenario a, Scenario b) {
  // where a scenario came from is not part of what it says
  a.source = b.source = "";
  EXPECT_TRUE(a == b) << scenario_to_yaml_text(a) << "\n---\n" << scenario_to_yaml_text(b);
}

/// A scenario with every field away from its default, values that print long.
Scenario rich_scenario() {
  Scenario s;
  s.name = "rich_1.0-b";
  s.duration_s = 12.345678901234567;
  s.seed = 18446744073709551615ull;
  s.log_period_s = 0.1 + 0.2;  // 0.30000000000000004
  s.people_rate_hz = 10.0 / 3.0;
  s.robot.start = {-1.0 / 3.0, 2.0 / 7.0};
  s.robot.heading_deg = -123.456;
  s.robot.algorithm = controller::AlgorithmId::kBaseFirst;
  s.robot.params = {
      {"safe_distance_mm", 707}, {"arm_mapping", 1}, {"arm_hold_ms", 150}, {"base_hold_ms", 1}};
  s.metrics.safe_distance_m = 0.7071067811865476;
  sim::HumanSpec walker;
  walker.start = {3.0, -0.1};
  walker.radius_m = 0.25;
  sim::Leg go;
  go.target = {0.4, 1e-9};
  go.speed_mps = 1.2;
  sim::Leg wait;
  wait.is_wait = true;
  wait.wait_s = 2.5;
  walker.path = {go, wait, go};
  sim::HumanSpec stander;
  stander.start = {-2.0, 1.0};
  stander.model = sim::HumanModelKind::kSocialForce;
  stander.desired_speed_mps = 1.3;
  stander.robot_as = sim::RobotAs::kObstacle;
  stander.behavior = sim::Behavior::kCurious;
  stander.behavior_dist_m = 2.5;
  stander.behavior_duration_s = 12.5;
  stander.behavior_once = true;
  // drawn per run; the numbers above are the spreads' centres, as the reader sets them
  stander.desired_speed_spread = {sim::Spread::Kind::kNormal, 1.3, 0.25, 0.7, 1.9};
  stander.behavior_dist_spread = {sim::Spread::Kind::kUniform, 0.0, 0.0, 2.0, 3.0};
  sim::Leg free_go;  // a reactive person's leg needs no speed
  free_go.target = {-2.0, -1.0};
  stander.path = {free_go};
  s.humans = {walker, stander};
  s.obstacles = {{{-3.0, 2.9}, {3.0, 3.0}}, {{5.0, -1.0}, {5.1, 1.0}}};
  s.sensors = {0.26, 25.0, 0.03, 3.5, 0.001, -5.5, 0.01, 0.05, 0.04, 12e-6, 2.5e-4};
  s.platform = {0.3, 0.22, 0.25, 0.09, 0.01, 15.0, 0.3, 0.2, 250.0};
  s.ssm = {1.25, 1.75, 0.4, 0.05, 0.02, 0.85, 0.01};
  return s;
}

// --- what parses ----------------------------------------------------------------------

TEST(ScenarioYaml, MinimalExampleGetsTheDefaults) {
  const Scenario s = parse_scenario_text(kMinimal, kSource);
  Scenario expected;
  expected.name = "minimal";
  expected.duration_s = 5.0;
  expected.robot.start = {0.0, 0.0};
  expected.robot.algorithm = controller::AlgorithmId::kBaseFirst;
  sim::HumanSpec person;
  person.start = {1.0, 0.0};
  expected.humans = {person};
  expect_same(s, expected);
  // the defaults themselves, spelled out where the schema states them
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.log_period_s, 0.01);
  EXPECT_TRUE(s.robot.params.empty());
  EXPECT_EQ(s.params(), controller::algorithm_defaults(s.robot.algorithm));
  EXPECT_EQ(s.metrics.safe_distance_m, 0.5);
  EXPECT_EQ(s.humans[0].radius_m, 0.2);
  EXPECT_TRUE(s.humans[0].path.empty());
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_EQ(s.source, kSource);
}

TEST(ScenarioYaml, FullExampleParsesToItsValues) {
  const Scenario s = parse_scenario_text(kFull, kSource);
  EXPECT_EQ(s.name, "head-on");
  EXPECT_EQ(s.duration_s, 20.0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.log_period_s, 0.01);
  EXPECT_EQ(s.robot.start, sim::Vec2(0.0, 0.0));
  EXPECT_EQ(s.robot.heading_deg, 0.0);
  EXPECT_EQ(s.robot.algorithm, controller::AlgorithmId::kArmFirst);
  // the old spellings of the paper parameters, in their declared units
  EXPECT_EQ(s.param("safe_distance_mm"), 500);
  EXPECT_EQ(s.param("arm_mapping"), 0);
  EXPECT_EQ(s.param("arm_hold_ms"), 200);
  EXPECT_EQ(s.param("base_hold_ms"), 500);
  EXPECT_EQ(s.metrics.safe_distance_m, 0.5);
  ASSERT_EQ(s.humans.size(), 1u);
  EXPECT_EQ(s.humans[0].start, sim::Vec2(2.0, 0.0));
  EXPECT_EQ(s.humans[0].radius_m, 0.2);
  ASSERT_EQ(s.humans[0].path.size(), 2u);
  EXPECT_FALSE(s.humans[0].path[0].is_wait);
  EXPECT_EQ(s.humans[0].path[0].target, sim::Vec2(0.6, 0.0));
  EXPECT_EQ(s.humans[0].path[0].speed_mps, 0.5);
  EXPECT_TRUE(s.humans[0].path[1].is_wait);
  EXPECT_EQ(s.humans[0].path[1].wait_s, 2.0);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].min, sim::Vec2(-3.0, 2.9));
  EXPECT_EQ(s.obstacles[0].max, sim::Vec2(3.0, 3.0));
  EXPECT_EQ(s.sensors.noise_sd_m, 0.0);
  EXPECT_EQ(s.sensors.dropout_prob, 0.0);
  EXPECT_EQ(s.platform.top_speed_mps, 0.2045);
}

TEST(ScenarioYaml, AcceptsFlowStyleSignsExponentsAndEmptyOptionalSections) {
  const Scenario s = parse_scenario_text(
      "{name: flow, duration_s: 2e1, seed: +7, robot: {start: [-1, +.5], algorithm: arm-first},"
      " humans: [{start: [3, 0], path: []}], obstacles: , sensors: , platform: }",
      kSource);
  EXPECT_EQ(s.duration_s, 20.0);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.robot.start, sim::Vec2(-1.0, 0.5));
  EXPECT_TRUE(s.obstacles.empty());
}

TEST(ScenarioYaml, LoadsAFileAndRecordsItsPath) {
  const std::string path = ::testing::TempDir() + "/scenario_yaml_test_full.yaml";
  std::ofstream(path) << kFull;
  const Scenario s = load_scenario_file(path);
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.name, "head-on");
  std::filesystem::remove(path);
}

// --- what does not: one case per rule -------------------------------------------------

struct ErrorCase {
  const char* test_name;
  std::vector<std::pair<std::string, std::string>> edits;  ///< Applied to `base`.
  const char* position;                                    ///< "LINE:COLUMN".
  std::vector<const char*> words;                          ///< All in the message.
  const char* base = kFull;                                ///< The text edited.
};

void PrintTo(const ErrorCase& c, std::ostream* os) {
  *os << c.test_name;
}

class ScenarioYamlError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ScenarioYamlError, NamesFileLineColumnAndCause) {
  const ErrorCase& c = GetParam();
  const std::string text = edited(c.base, c.edits);
  try {
    parse_scenario_text(text, kSource);
    FAIL() << "no error for:\n" << text;
  } catch (const ScenarioError& e) {
    const std::string what = e.what();
    // HRIBENCH_PRINT_ERRORS=1 prints every message, to proofread them together
    if (std::getenv("HRIBENCH_PRINT_ERRORS") != nullptr) std::printf("%s\n", e.what());
    EXPECT_THAT(what, HasSubstr(std::string(kSource) + ":" + c.position + ": ")) << what;
    for (const char* word : c.words) EXPECT_THAT(what, HasSubstr(word)) << what;
    EXPECT_EQ(e.file(), kSource);
    EXPECT_EQ(std::to_string(e.line()) + ":" + std::to_string(e.column()), c.position);
  }
}

const ErrorCase kErrorCases[] = {
    // keys
    {"UnknownKeyInALeg",
     {{"speed_mps: 0.5", "sped_mps: 0.5"}},
     "18:9",
     {"unknown key 'sped_mps' in a path leg", "(expected: go, speed_mps, wait_s)",
      "did you mean 'speed_mps'?"}},
    {"UnknownTopLevelKey",
     {{"duration_s: 20", "duration_s: 20\ndurations: 3"}},
     "3:1",
     {"unknown key 'durations'", "did you mean 'duration_s'?"}},
    {"UnknownKeyInSensors",
     {{"noise_sd_m: 0.0", "noise_m: 0.0"}},
     "23:3",
     {"unknown key 'noise_m' in sensors", "did you mean 'noise_sd_m'?"}},
    {"MissingRequiredKey",
     {{"  algorithm: arm-first", "  # algorithm"}},
     "6:3",
     {"missing required key 'algorithm' in robot"}},
    {"MissingTopLevelKey",
     {{"duration_s: 20", "# duration_s"}},
     "1:1",
     {"missing required key 'duration_s'"}},
    {"DuplicateKey",
     {{"seed: 1", "seed: 1\nseed: 2"}},
     "4:1",
     {"duplicate key 'seed'", "first at line 3"}},
    // types
    {"StringWhereANumberIsExpected",
     {{"duration_s: 20", "duration_s: twenty"}},
     "2:13",
     {"duration_s must be a number, got 'twenty'"}},
    {"QuotedNumberIsAString",
     {{"duration_s: 20", "duration_s: \"20\""}},
     "2:13",
     {"duration_s must be a number", "string"}},
    {"ScalarWhereAListIsExpected",
     {{"start: [0.0, 0.0]", "start: 0.0"}},
     "6:10",
     {"start must be a list of 2 numbers [x, y], got '0.0'"}},
    {"ListOfTheWrongLength",
     {{"start: [0.0, 0.0]", "start: [0.0, 0.0, 1.0]"}},
     "6:10",
     {"start must be a list of 2 numbers", "got a list of 3"}},
    {"StringInAList",
     {{"start: [0.0, 0.0]", "start: [0.0, north]"}},
     "6:16",
     {"start[1] must be a number, got 'north'"}},
    {"MapWhereAListIsExpected",
     {{"  - box: [[-3.0, 2.9], [3.0, 3.0]]", "  box: 1"}},
     "21:3",
     {"obstacles must be a list, got a map"}},
    {"NullValue",
     {{"duration_s: 20", "duration_s:"}},
     "2:1",
     {"duration_s must be a number, got nothing"}},
    {"NonIntegerSeed",
     {{"seed: 1", "seed: 1.5"}},
     "3:7",
     {"seed must be a non-negative integer, got '1.5'"}},
    {"NegativeSeed", {{"seed: 1", "seed: -1"}}, "3:7", {"seed must be a non-negative integer"}},
    {"InfiniteNumber",
     {{"duration_s: 20", "duration_s: .inf"}},
     "2:13",
     {"duration_s must be a finite number"}},
    {"NotANumber", {{"heading_deg: 0", "heading_deg: .nan"}}, "7:16", {"finite"}},
    // values
    {"NegativeSpeed",
     {{"speed_mps: 0.5", "speed_mps: -0.5"}},
     "18:20",
     {"speed_mps must be >= 0.01, got -0.5 (valid: [0.01, 10] m/s"}},
    {"ZeroRadius",
     {{"radius_m: 0.2", "radius_m: 0"}},
     "15:15",
     {"radius_m must be >= 0.05, got 0"}},
    {"NegativeRadius",
     {{"radius_m: 0.2", "radius_m: -0.1"}},
     "15:15",
     {"radius_m must be >= 0.05, got -0.1"}},
    {"ZeroBaseRadius",
     {{"  top_speed_mps: 0.2045", "  base_radius_m: 0"}},
     "26:18",
     {"base_radius_m must be >= 0.05"}},
    {"ProbabilityAboveOne",
     {{"dropout_prob: 0.0", "dropout_prob: 1.5"}},
     "24:17",
     {"dropout_prob must be <= 1, got 1.5"}},
    {"ProbabilityBelowZero",
     {{"dropout_prob: 0.0", "dropout_prob: -0.01"}},
     "24:17",
     {"dropout_prob must be >= 0, got -0.01"}},
    {"NegativeNoise",
     {{"noise_sd_m: 0.0", "noise_sd_m: -1"}},
     "23:15",
     {"noise_sd_m must be >= 0"}},
    {"ZeroDuration",
     {{"duration_s: 20", "duration_s: 0"}},
     "2:13",
     {"duration_s must be >= 0.001, got 0"}},
    {"DurationOverAnHour",
     {{"duration_s: 20", "duration_s: 3601"}},
     "2:13",
     {"duration_s must be <= 3600"}},
    {"NegativeWait", {{"wait_s: 2", "wait_s: -2"}}, "19:17", {"wait_s must be >= 0"}},
    {"SafeDistanceBeyondRange",
     {{"safe_distance_m: 0.5", "safe_distance_m: 4.5"}},
     "9:20",
     {"safe_distance_m must be <= 4"}},
    {"ConeOfHalfTheCircle",
     {{"noise_sd_m: 0.0", "cone_deg: 180"}},
     "23:13",
     {"cone_deg must be < 180"}},
    {"BelowAbsoluteZero",
     {{"noise_sd_m: 0.0", "temperature_c: -300"}},
     "23:18",
     {"temperature_c must be >= -40, got -300 (valid: [-40, 85] degC"}},
    // the plausible ranges: in-range values that once broke the model, and huge coordinates
    {"TinyResolution",
     {{"noise_sd_m: 0.0", "resolution_m: 1e-320"}},
     "23:17",
     {"resolution_m must be >= 0.0001, got 1e-320 (valid: [0.0001, 1] m: readings are rounded"}},
    {"NearAbsoluteZero",
     {{"noise_sd_m: 0.0", "temperature_c: -273"}},
     "23:18",
     {"temperature_c must be >= -40, got -273"}},
    {"TinyWheel",
     {{"  top_speed_mps: 0.2045", "  wheel_radius_m: 1e-320"}},
     "26:19",
     {"wheel_radius_m must be >= 0.01, got 1e-320"}},
    {"RunOfNoMicrosecond",
     {{"duration_s: 20", "duration_s: 1e-7"}},
     "2:13",
     {"duration_s must be >= 0.001, got 1e-7 (valid: [0.001, 3600] s: at least one 1 ms"}},
    {"HugeRobotStart",
     {{"start: [0.0, 0.0]", "start: [1e160, 0.0]"}},
     "6:11",
     {"start[0] must be <= 1000, got 1e160 (valid: [-1000, 1000] m: the bench is"}},
    {"HugePersonStart",
     {{"start: [2.0, 0.0]", "start: [2.0, -1e160]"}},
     "14:18",
     {"start[1] must be >= -1000, got -1e160"}},
    {"HugeGoal", {{"go: [0.6, 0.0]", "go: [1001, 0.0]"}}, "17:14", {"go[0] must be <= 1000"}},
    {"HugeObstacle",
     {{"[[-3.0, 2.9], [3.0, 3.0]]", "[[-3.0, 2.9], [3.0, 1e160]]"}},
     "21:30",
     {"box[1][1] must be <= 1000, got 1e160"}},
    {"WaitBeyondAnyRun", {{"wait_s: 2", "wait_s: 1e308"}}, "19:17", {"wait_s must be <= 3600"}},
    {"CrawlingWalker",
     {{"speed_mps: 0.5", "speed_mps: 1e-300"}},
     "18:20",
     {"speed_mps must be >= 0.01"}},
    {"SlowestBase",
     {{"  top_speed_mps: 0.2045", "  top_speed_mps: 1e-9"}},
     "26:18",
     {"top_speed_mps must be >= 0.001"}},
    {"TraceRowsFinerThanASimulationStep",
     {{"log_period_s: 0.01", "log_period_s: 1e-6"}},
     "4:15",
     {"log_period_s must be >= 0.001"}},
    {"PeopleDecidingLessThanOnceASecond",
     {{"log_period_s: 0.01", "log_period_s: 0.01\npeople_rate_hz: 0.5"}},
     "5:17",
     {"people_rate_hz must be >= 1"}},
    {"MinRangeNotBelowMaxRange",
     {{"noise_sd_m: 0.0", "min_range_m: 2\n  max_range_m: 1"}},
     "24:16",
     {"min_range_m (2) must be less than max_range_m (1)"}},
    {"FootprintWiderThanArm",
     {{"top_speed_mps: 0.2045", "footprint_radius_m: 0.3"}},
     "26:23",
     {"footprint_radius_m (0.3) must not exceed arm_length_m (0.21)"}},
    {"UnknownAlgorithm",
     {{"algorithm: arm-first", "algorithm: arm-frist"}},
     "8:14",
     {"unknown algorithm 'arm-frist'", "arm-first, base-first", "did you mean 'arm-first'?"}},
    {"UnknownArmMapping",
     {{"arm_mapping: geometric", "arm_mapping: table"}},
     "10:16",
     {"unknown arm_mapping 'table'", "(expected: geometric, paper)"}},
    {"NameWithASpace",
     {{"name: head-on", "name: head on"}},
     "1:7",
     {"name must be", "A-Z a-z 0-9 . _ -", "got 'head on'"}},
    {"NameLeavingTheDirectory", {{"name: head-on", "name: .."}}, "1:7", {"name must be"}},
    {"EmptyHumans",
     {{"humans:\n  - start: [1, 0]", "humans: []"}},
     "6:9",
     {"humans must list at least one person"},
     kMinimal},
    {"NoHumans",
     {{"humans:\n  - start: [1, 0]", "humans:"}},
     "6:1",
     {"humans must list at least one person"},
     kMinimal},
    {"HumansNotAList",
     {{"  - start: [1, 0]", "  start: [1, 0]"}},
     "7:3",
     {"humans must be a list, got a map"},
     kMinimal},
    // legs
    {"GoWithoutSpeed",
     {{"        speed_mps: 0.5", "        # no speed"}},
     "17:9",
     {"missing required key 'speed_mps' in a path leg"}},
    {"SpeedWithoutGo",
     {{"- go: [0.6, 0.0]", "- speed_mps: 1"}, {"        speed_mps: 0.5", ""}},
     "17:9",
     {"missing required key 'go'"}},
    {"GoAndWait",
     {{"speed_mps: 0.5", "speed_mps: 0.5\n        wait_s: 1"}},
     "17:9",
     {"either {go, speed_mps} or {wait_s}, not both"}},
    {"EmptyLeg", {{"- wait_s: 2", "- {}"}}, "19:9", {"a path leg needs either"}},
    // people's models and behaviours
    {"UnknownModel",
     {{"    radius_m: 0.2", "    radius_m: 0.2\n    model: social"}},
     "16:12",
     {"unknown model 'social'", "(expected: scripted, social-force, orca)"}},
    {"BehaviorNeedsSocialForce",
     {{"    radius_m: 0.2", "    radius_m: 0.2\n    model: orca\n    behavior: scared"}},
     "17:15",
     {"behavior 'scared' needs model: social-force (this person is orca)"}},
    {"BehaviorDistanceOutOfRange",
     {{"    radius_m: 0.2", "    radius_m: 0.2\n    model: social-force\n    behavior_dist_m: 30"}},
     "17:22",
     {"behavior_dist_m must be <= 20, got 30"}},
    {"DesiredSpeedNotPositive",
     {{"    radius_m: 0.2", "    radius_m: 0.2\n    desired_speed_mps: -1"}},
     "16:24",
     {"desired_speed_mps must be > 0, got -1"}},
    // drawn per person
    {"NormalSpreadWithANegativeStd",
     {{"    radius_m: 0.2",
       "    radius_m: 0.2\n    desired_speed_mps: {normal: {mean: 1.2, std: -0.1, min: 0.5, max: "
       "1.6}}"}},
     "16:50",
     {"desired_speed_mps.normal.std must be >= 0, got -0.1"}},
    {"NormalSpreadWithoutMax",
     {{"    radius_m: 0.2",
       "    radius_m: 0.2\n    desired_speed_mps: {normal: {mean: 1.2, std: 0.1, min: 0.5}}"}},
     "16:33",
     {"missing required key 'max' in the normal distribution of desired_speed_mps"}},
    {"NormalSpreadMeanOutsideItsClamp",
     {{"    radius_m: 0.2",
       "    radius_m: 0.2\n    desired_speed_mps: {normal: {mean: 1.8, std: 0.1, min: 0.5, max: "
       "1.6}}"}},
     "16:33",
     {"needs min <= mean <= max, got min 0.5, mean 1.8, max 1.6"}},
    {"NormalSpreadMinOutsideTheKeysRange",
     {{"    radius_m: 0.2",
       "    radius_m: 0.2\n    desired_speed_mps: {normal: {mean: 1.2, std: 0.1, min: 0, max: "
       "1.6}}"}},
     "16:60",
     {"desired_speed_mps.normal.min must be > 0, got 0"}},
    {"UniformSpreadPastTheKeysRange",
     {{"    radius_m: 0.2", "    radius_m: 0.2\n    behavior_duration_s: {uniform: [10, 5000]}"}},
     "16:41",
     {"behavior_duration_s.uniform[1] must be <= 3600, got 5000"}},
    {"UniformSpreadBackwards",
     {{"    radius_m: 0.2", "    radius_m: 0.2\n    behavior_dist_m: {uniform: [2, 1]}"}},
     "16:32",
     {"behavior_dist_m.uniform needs lo <= hi, got [2, 1]"}},
    {"UnknownSpread",
     {{"    radius_m: 0.2", "    radius_m: 0.2\n    desired_speed_mps: {gauss: {mean: 1}}"}},
     "16:25",
     {"unknown key 'gauss' in the distribution of desired_speed_mps"}},
    {"BehaviorOnceNotABoolean",
     {{"    radius_m: 0.2", "    radius_m: 0.2\n    behavior_once: maybe"}},
     "16:20",
     {"unknown value of behavior_once 'maybe'", "(expected: false, true)"}},
    {"UnknownRobotAs",
     {{"    radius_m: 0.2", "    radius_m: 0.2\n    robot_as: ghost"}},
     "16:15",
     {"unknown robot_as 'ghost'", "(expected: agent, obstacle, ignored)"}},
    // obstacles
    {"BoxCornersSwapped",
     {{"[[-3.0, 2.9], [3.0, 3.0]]", "[[3.0, 2.9], [-3.0, 3.0]]"}},
     "21:10",
     {"box needs xmin < xmax, got xmin 3 and xmax -3"}},
    {"BoxWithOneCorner",
     {{"[[-3.0, 2.9], [3.0, 3.0]]", "[[-3.0, 2.9]]"}},
     "21:10",
     {"box must be a list of 2 corners"}},
    {"RobotStartsInsideAnObstacle",
     {{"[[-3.0, 2.9], [3.0, 3.0]]", "[[0.2, -1], [1, 1]]"}},
     "6:10",
     {"the robot starts inside obstacle 1 (line 21)", "radius 0.25 m"}},
    {"RobotDiscIsThePlatformBase",
     {{"[[-3.0, 2.9], [3.0, 3.0]]", "[[0.4, -1], [1, 1]]"},
      {"top_speed_mps: 0.2045", "base_radius_m: 0.45"}},
     "6:10",
     {"the robot starts inside obstacle 1", "radius 0.45 m"}},
    {"PersonStartsInsideAnObstacle",
     {{"[[-3.0, 2.9], [3.0, 3.0]]", "[[1.5, -1], [1.9, 1]]"}},
     "14:12",
     {"person 1 starts inside obstacle 1", "radius 0.2 m at [2, 0]"}},
    // documents
    {"SyntaxError",
     {{"start: [0.0, 0.0]", "start: [0.0, 0.0"}},
     "7:3",
     {"YAML syntax error", "end of sequence flow not found"}},
    {"TwoDocuments", {{"platform:", "---\nplatform:"}}, "26:1", {"one YAML document"}},
};

INSTANTIATE_TEST_SUITE_P(Rules, ScenarioYamlError, ::testing::ValuesIn(kErrorCases),
                         [](const auto& info) { return std::string(info.param.test_name); });

TEST(ScenarioYaml, AStartClearOfObstaclesIsFine) {
  // the default 0.25 m base next to a box 0.3 m away, a person 0.05 m from another
  const std::string text =
      edited(kFull, {{"  - box: [[-3.0, 2.9], [3.0, 3.0]]",
                      "  - box: [[0.3, -1], [1, 1]]\n  - box: [[2.25, -1], [2.5, 1]]"}});
  EXPECT_EQ(parse_scenario_text(text, kSource).obstacles.size(), 2u);
}

TEST(ScenarioYaml, EmptyDocumentIsAnError) {
  EXPECT_THROW(parse_scenario_text("# nothing\n", kSource), ScenarioError);
  EXPECT_THROW(parse_scenario_text("[1, 2]\n", kSource), ScenarioError);
}

TEST(ScenarioYaml, MissingFileNamesTheFile) {
  const std::string path = ::testing::TempDir() + "/no-such-scenario.yaml";
  try {
    load_scenario_file(path);
    FAIL() << "no error for a missing file";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0);
    EXPECT_THAT(e.what(), HasSubstr(path + ": cannot open the scenario"));
  }
}

TEST(ScenarioYaml, ErrorsInAFileNameThePath) {
  const std::string path = ::testing::TempDir() + "/scenario_yaml_test_bad.yaml";
  std::ofstream(path) << edited(kFull, {{"speed_mps: 0.5", "speed_mps: -0.5"}});
  try {
    load_scenario_file(path);
    FAIL() << "no error for a negative speed";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ":18:20: speed_mps must be >= 0.01"));
  }
  std::filesystem::remove(path);
}

TEST(ScenarioYaml, ErrorWithoutAPositionLeavesItOut) {
  const ScenarioError e("built-in", 0, 0, "bad");
  EXPECT_STREQ(e.what(), "built-in: bad");
  EXPECT_STREQ(ScenarioError("f.yaml", 3, 4, "bad").what(), "f.yaml:3:4: bad");
  // a document built in code has no positions
  YAML::Node built = scenario_to_yaml(rich_scenario());
  built["duration_s"] = "-1";
  try {
    parse_scenario(built, "built-in");
    FAIL() << "no error for a negative duration";
  } catch (const ScenarioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("built-in: duration_s must be >= 0.001, got -1"));
  }
}

// --- writing --------------------------------------------------------------------------

TEST(ScenarioYaml, RoundTripsEveryFieldExactly) {
  const Scenario rich = rich_scenario();
  const Scenario via_node = parse_scenario(scenario_to_yaml(rich), "x");
  expect_same(via_node, rich);
  EXPECT_EQ(via_node.source, "x");
  // through text as well: what a run directory keeps
  const std::string text = scenario_to_yaml_text(rich);
  expect_same(parse_scenario_text(text, "x"), rich);
  EXPECT_THAT(text, HasSubstr("log_period_s: 0.30000000000000004"));
  EXPECT_THAT(text, HasSubstr("seed: 18446744073709551615"));
}

TEST(ScenarioYaml, RoundTripsTheFullExample) {
  const Scenario s = parse_scenario_text(kFull, kSource);
  expect_same(parse_scenario_text(scenario_to_yaml_text(s), "x"), s);
}

/// Keys of a map node, in order.
std::vector<std::string> keys(const YAML::Node& map) {
  std::vector<std::string> out;
  for (const auto& kv : map) out.push_back(kv.first.Scalar());
  return out;
}

TEST(ScenarioYaml, WritesEveryKeyInSchemaOrder) {
  const YAML::Node y = scenario_to_yaml(rich_scenario());
  using V = std::vector<std::string>;
  EXPECT_EQ(keys(y), (V{"name", "duration_s", "seed", "log_period_s", "people_rate_hz", "robot",
                        "humans", "obstacles", "sensors", "platform", "ssm", "metrics"}));
  EXPECT_EQ(keys(y["robot"]), (V{"start", "heading_deg", "algorithm", "safe_distance_m",
                                 "arm_mapping", "arm_hold_s", "base_hold_s"}));
  EXPECT_EQ(keys(y["humans"][0]),
            (V{"start", "radius_m", "path", "model", "desired_speed_mps", "robot_as", "behavior",
               "behavior_dist_m", "behavior_duration_s", "behavior_once"}));
  EXPECT_EQ(keys(y["humans"][1]["path"][0]), (V{"go"}));
  EXPECT_EQ(y["humans"][1]["model"].Scalar(), "social-force");
  EXPECT_EQ(y["humans"][1]["behavior_once"].Scalar(), "true");
  EXPECT_EQ(keys(y["humans"][0]["path"][0]), (V{"go", "speed_mps"}));
  EXPECT_EQ(keys(y["humans"][0]["path"][1]), (V{"wait_s"}));
  EXPECT_EQ(keys(y["obstacles"][0]), (V{"box"}));
  EXPECT_EQ(keys(y["sensors"]), (V{"ring_radius_m", "cone_deg", "min_range_m", "max_range_m",
                                   "resolution_m", "temperature_c", "noise_sd_m", "dropout_prob",
                                   "no_echo_s", "trigger_s", "burst_s"}));
  EXPECT_EQ(keys(y["platform"]), (V{"base_radius_m", "wheel_radius_m", "top_speed_mps",
                                    "spin_up_tau_s", "spin_down_tau_s", "motor_deadband_pct",
                                    "arm_length_m", "footprint_radius_m", "servo_speed_dps"}));
  EXPECT_EQ(keys(y["ssm"]), (V{"human_speed_mps", "human_speed_near_mps", "near_distance_m",
                               "added_reaction_time_s", "added_stopping_time_s",
                               "intrusion_distance_m", "position_uncertainty_m"}));
  EXPECT_EQ(y["robot"]["algorithm"].Scalar(), "base-first");
  EXPECT_EQ(y["robot"]["arm_mapping"].Scalar(), "paper");
  EXPECT_EQ(y["robot"]["safe_distance_m"].Scalar(), "0.707");
  EXPECT_EQ(keys(y["metrics"]), (V{"safe_distance_m"}));
  // canonically, every declared parameter under robot.params instead
  const YAML::Node c = scenario_to_yaml(rich_scenario(), ParamSpelling::kCanonical);
  EXPECT_EQ(keys(c["robot"]), (V{"start", "heading_deg", "algorithm", "params"}));
  EXPECT_EQ(keys(c["robot"]["params"]),
            (V{"safe_distance_mm", "arm_hold_ms", "base_hold_ms", "arm_mapping"}));
  EXPECT_EQ(c["robot"]["params"]["arm_mapping"].Scalar(), "paper");
  expect_same(parse_scenario(c, "x"), rich_scenario());
}

TEST(ScenarioYaml, MetricsAreLeftOutAtTheirDefault) {
  // a file without metrics: writes as before this section existed
  const YAML::Node y = scenario_to_yaml(parse_scenario_text(kFull, kSource));
  EXPECT_FALSE(y["metrics"].IsDefined());
}

/// Every key below `node`, recursively.
void collect_keys(const YAML::Node& node, std::vector<std::string>* out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      out->push_back(kv.first.Scalar());
      collect_keys(kv.second, out);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) collect_keys(item, out);
  }
}

TEST(ScenarioYaml, AnOrcaPersonWalksAtCrowdNavsSpeedUnlessTold) {
  const Scenario s = parse_scenario_text(
      edited(kFull, {{"    radius_m: 0.2", "    radius_m: 0.2\n    model: orca"}}), kSource);
  EXPECT_EQ(s.humans[0].model, sim::HumanModelKind::kOrca);
  EXPECT_EQ(s.humans[0].desired_speed_mps, 1.0);
  const Scenario t = parse_scenario_text(
      edited(kFull, {{"    radius_m: 0.2", "    radius_m: 0.2\n    model: social-force"}}),
      kSource);
  EXPECT_EQ(t.humans[0].desired_speed_mps, 1.2);
  EXPECT_EQ(t.humans[0].robot_as, sim::RobotAs::kAgent);
  EXPECT_EQ(t.humans[0].behavior, sim::Behavior::kRegular);
}

TEST(ScenarioYaml, DocsDescribeEveryKey) {
  const auto docs = test_support::source_dir() / "docs" / "scenarios.md";
  std::ifstream in(docs);
  ASSERT_TRUE(in) << "cannot open " << docs;
  std::stringstream text;
  text << in.rdbuf();
  std::vector<std::string> all;
  collect_keys(scenario_to_yaml(rich_scenario()), &all);
  for (const auto& key : all) {
    EXPECT_THAT(text.str(), HasSubstr("`" + key + "`")) << "docs/scenarios.md lacks " << key;
  }
}

TEST(ScenarioYaml, DocsGiveTheRangeOfEveryNumberKey) {
  // each number key's table row (| `key` | ... |) shows the range of plausible_ranges.h
  const auto docs = test_support::source_dir() / "docs" / "scenarios.md";
  std::ifstream in(docs);
  ASSERT_TRUE(in) << "cannot open " << docs;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  const std::vector<KeyRange> ranges = scenario_key_ranges();
  EXPECT_GE(ranges.size(), 30u);
  for (const KeyRange& k : ranges) {
    const std::string row = "| `" + k.key + "` |";
    const std::string range = range_text(k.range);
    bool found = false;
    for (const auto& line : lines) {
      found = found || (line.rfind(row, 0) == 0 && line.find("| " + range) != std::string::npos);
    }
    EXPECT_TRUE(found) << "docs/scenarios.md: no row " << row << " with the range " << range;
  }
}

TEST(ScenarioYaml, EveryNumberKeyHasBothEndsAndAReason) {
  for (const KeyRange& k : scenario_key_ranges()) {
    EXPECT_TRUE(std::isfinite(k.range.lo) && std::isfinite(k.range.hi)) << k.key;
    EXPECT_LT(k.range.lo, k.range.hi) << k.key;
    ASSERT_NE(k.range.why, nullptr) << k.key;
    EXPECT_GT(std::string(k.range.why).size(), 5u) << k.key;
  }
}

TEST(ScenarioYaml, TheShippedDefaultsAreInTheirRanges) {
  // a scenario of nothing but defaults writes back and loads again: every default in range
  const Scenario s = parse_scenario_text(kMinimal, kSource);
  EXPECT_NO_THROW(parse_scenario_text(scenario_to_yaml_text(s), kSource));
}

}  // namespace
}  // namespace hribench::core
