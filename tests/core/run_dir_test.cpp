// The run directory: summary.json's keys and nulls, events.csv's text for hand-made
// events, and write_run_dir's files. (trace.csv's text is trace_test's business; here the
// trace is an opaque string that must land in the file unchanged.)
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/core/run_dir.h"
#include "hribench/core/version.h"
#include "test_support.h"

namespace hribench::core {
namespace {

namespace fs = std::filesystem;

RunOutput hand_made_run() {
  RunOutput r;
  r.scenario = "hand-made";
  r.algorithm = "base-first";
  r.seed = 7;
  r.safe_distance_m = 0.5;
  r.summary.duration_s = 12.5;
  r.summary.contacts = 2;
  r.summary.first_contact_s = 3.25;
  r.summary.reaction_latency_s = 0.125;
  r.summary.max_reaction_latency_s = 0.25;
  r.summary.intrusions = 3;
  r.summary.loops = 40;
  r.summary.avg_speed_mps = {0.25, 1.5};
  return r;
}

std::vector<std::string> keys_of(const nlohmann::ordered_json& j) {
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  return keys;
}

ActuatorEvent arm_event(int64_t t_us, uint8_t servo1_deg, uint8_t servo2_deg) {
  ActuatorEvent e;
  e.t_us = t_us;
  e.kind = ActuatorEvent::Kind::kArm;
  e.arm = {servo1_deg, servo2_deg};
  return e;
}

ActuatorEvent base_event(int64_t t_us, int8_t a, int8_t b, int8_t c) {
  ActuatorEvent e;
  e.t_us = t_us;
  e.kind = ActuatorEvent::Kind::kBase;
  e.drive[0] = a;
  e.drive[1] = b;
  e.drive[2] = c;
  return e;
}

TEST(RunDir, SummaryKeysAreTheContractsInItsOrderThenTheExtras) {
  const std::vector<std::string> contract = {"scenario",
                                             "algorithm",
                                             "seed",
                                             "duration_s",
                                             "min_clearance_m",
                                             "min_arm_clearance_m",
                                             "contacts",
                                             "contact_time_s",
                                             "first_contact_s",
                                             "time_unsafe_s",
                                             "reaction_latency_s",
                                             "max_reaction_latency_s",
                                             "unanswered_intrusions",
                                             "arm_reactions",
                                             "base_moves",
                                             "base_travel_m",
                                             "pings",
                                             "missed_pings",
                                             "obstacle_contacts",
                                             "version"};
  const std::vector<std::string> extras = {"runner",
                                           "safe_distance_m",
                                           "params",
                                           "intrusions",
                                           "time_unsafe_at_rest_s",
                                           "loops",
                                           "mean_loop_s",
                                           "robot_on_person_contacts",
                                           "person_on_robot_contacts",
                                           "intimate_space_time_pct",
                                           "personal_space_time_pct",
                                           "social_space_time_pct",
                                           "danger_frequency",
                                           "min_time_to_collision_s",
                                           "path_length_m",
                                           "time_not_moving_s",
                                           "avg_speed_mps",
                                           "min_ssm_margin_m",
                                           "ssm_violation_time_s",
                                           "ssm_reaction_time_s",
                                           "faults"};
  std::vector<std::string> want = contract;
  want.insert(want.end(), extras.begin(), extras.end());
  EXPECT_EQ(keys_of(summary_json(hand_made_run())), want);
}

TEST(RunDir, SummaryHoldsTheRunsValues) {
  const nlohmann::ordered_json j = summary_json(hand_made_run());
  EXPECT_EQ(j["scenario"], "hand-made");
  EXPECT_EQ(j["algorithm"], "base-first");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["duration_s"], 12.5);
  EXPECT_EQ(j["contacts"], 2);
  EXPECT_EQ(j["first_contact_s"], 3.25);
  EXPECT_EQ(j["reaction_latency_s"], 0.125);
  EXPECT_EQ(j["max_reaction_latency_s"], 0.25);
  EXPECT_EQ(j["intrusions"], 3);
  EXPECT_EQ(j["loops"], 40);
  EXPECT_EQ(j["version"], kVersion);
  EXPECT_EQ(j["runner"], "native");
  EXPECT_EQ(j["safe_distance_m"], 0.5);
  // one average speed per person, as an array
  EXPECT_EQ(j["avg_speed_mps"].dump(), "[0.25,1.5]");
  EXPECT_TRUE(j["min_time_to_collision_s"].is_null());
}

TEST(RunDir, EmptyOptionalsAreJsonNull) {
  RunOutput r = hand_made_run();
  r.summary.first_contact_s.reset();
  r.summary.reaction_latency_s.reset();
  r.summary.max_reaction_latency_s.reset();
  const std::string text = summary_json(r).dump(2);
  EXPECT_NE(text.find("\"first_contact_s\": null"), std::string::npos) << text;
  EXPECT_NE(text.find("\"reaction_latency_s\": null"), std::string::npos) << text;
  EXPECT_NE(text.find("\"max_reaction_latency_s\": null"), std::string::npos) << text;
}

TEST(RunDir, DocsDescribeEverySummaryKey) {
  const std::string doc = test_support::read(test_support::source_dir() / "docs/metrics.md");
  ASSERT_FALSE(doc.empty()) << "docs/metrics.md not found";
  for (const std::string& key : keys_of(summary_json(hand_made_run()))) {
    EXPECT_NE(doc.find("`" + key + "`"), std::string::npos) << key << " is not in docs/metrics.md";
  }
}

TEST(RunDir, EventsCsvNamesArmPosesPrimitivesStopsAndOtherDrives) {
  RunOutput r;
  int8_t minus_m[controller::kNumWheels];
  controller::primitive_drive(controller::Primitive::kMinusM, minus_m);  // {100, -100, 0}
  r.events = {arm_event(250'000, 45, 90), base_event(1'500'000, minus_m[0], minus_m[1], minus_m[2]),
              base_event(2'000'001, 0, 0, 0), base_event(3'000'000, 50, -50, 0),
              arm_event(4'000'000, 90, 90)};
  EXPECT_EQ(events_csv(r),
            "t_s,actuator,command\n"
            "0.250000,arm,45/90\n"
            "1.500000,base,-M\n"
            "2.000001,base,stop\n"
            "3.000000,base,50/-50/0\n"
            "4.000000,arm,90/90\n");
}

TEST(RunDir, MissedPingsCsvGivesTimeSensorFromOneAndBothRanges) {
  RunOutput r;
  EXPECT_EQ(missed_pings_csv(r), "t_s,sensor,person_m,reported_m\n");
  r.missed_pings = {{1'234'567, 0, 0.4213, std::nullopt}, {2'000'000, 5, 0.3, 0.6004}};
  EXPECT_EQ(missed_pings_csv(r),
            "t_s,sensor,person_m,reported_m\n"
            "1.234567,1,0.421,\n"
            "2.000000,6,0.300,0.600\n");
}

TEST(RunDir, EventsCsvOfARunWithoutCommandsIsTheHeader) {
  EXPECT_EQ(events_csv(RunOutput{}), "t_s,actuator,command\n");
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

TEST(RunDir, WritesTheThreeFilesWholeAndNothingElse) {
  const fs::path dir = test_support::fresh_dir("run-dir") / "nested" / "run";
  RunOutput r = hand_made_run();
  TraceRow row;
  row.t_us = 10'000;
  r.trace = {TraceRow{}, row};
  r.events = {arm_event(250'000, 45, 90)};
  write_run_dir(dir, r);  // creates the missing parents too
  EXPECT_EQ(names_in(dir),
            (std::set<std::string>{"events.csv", "missed_pings.csv", "summary.json", "trace.csv"}));
  EXPECT_EQ(test_support::read(dir / "trace.csv"), trace_csv(r.trace, r.num_humans));
  EXPECT_EQ(test_support::read(dir / "events.csv"), events_csv(r));
  EXPECT_EQ(test_support::read(dir / "summary.json"), summary_json(r).dump(2) + "\n");
  fs::remove_all(dir.parent_path().parent_path());
}

TEST(RunDir, AnUntracedRunWritesNoTrace) {
  const fs::path dir = test_support::fresh_dir("run-dir-untraced");
  write_run_dir(dir, hand_made_run());
  EXPECT_EQ(names_in(dir),
            (std::set<std::string>{"events.csv", "missed_pings.csv", "summary.json"}));
  fs::remove_all(dir);
}

TEST(RunDir, RewritingADirectoryReplacesItsFilesAndLeavesNoTemporaries) {
  const fs::path dir = test_support::fresh_dir("run-dir-again");
  RunOutput r = hand_made_run();
  r.trace = {TraceRow{}};
  write_run_dir(dir, r);
  TraceRow later;
  later.t_us = 20'000;
  r.trace = {later};
  r.seed = 8;
  write_run_dir(dir, r);
  EXPECT_EQ(names_in(dir),
            (std::set<std::string>{"events.csv", "missed_pings.csv", "summary.json", "trace.csv"}));
  EXPECT_EQ(test_support::read(dir / "trace.csv"), trace_csv({later}, r.num_humans));
  EXPECT_NE(test_support::read(dir / "summary.json").find("\"seed\": 8"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hribench::core
