// hribench compare as a user runs it: two simulated runs of the paper's scenario 1 (arm-first
// and base-first), a run against itself, a run without ground truth (nulls and empty
// cells, as a lab run recorded without a track has), and bad run directories.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hribench/core/csv.h"
#include "test_support.h"

namespace hribench {
namespace {

namespace fs = std::filesystem;

using Result = test_support::CommandResult;

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::fresh_dir("compare-cli");
    for (const char* algorithm : {"arm-first", "base-first"}) {
      const Result r =
          run(fmt::format("run '{}' --algorithm {} --out {}", scenario(), algorithm, algorithm));
      ASSERT_EQ(r.status, 0) << r.err;
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args) {
    return test_support::run_in(dir_, "'" HRIBENCH_EXE "' " + args);
  }
  static std::string scenario() {
    return (test_support::source_dir() / "scenarios" / "paper-s1.yaml").string();
  }
  nlohmann::json summary(const std::string& run) const {
    return nlohmann::json::parse(test_support::read(dir_ / run / "summary.json"));
  }
  core::CsvTable table(const fs::path& p) const {
    return core::parse_csv(test_support::read(p), p.string());
  }
  // compare.csv as {(metric, run) -> value text}, and the same for the differences
  std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> metrics(
      const std::string& out) const {
    const core::CsvTable t = table(dir_ / out / "compare.csv");
    std::map<std::pair<std::string, std::string>, std::pair<std::string, std::string>> m;
    for (const auto& row : t.rows) m[{row[0], row[1]}] = {row[3], row[4]};
    return m;
  }
  fs::path dir_;
};

TEST_F(CompareCli, TwoAlgorithmsGiveTheirSummariesTheirEventsAndOverlaidPanels) {
  const Result r = run("compare arm-first base-first --scenario '" + scenario() + "' --out c");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("c: 2 runs of paper-s1"), std::string::npos) << r.out;

  // every metric of both summaries, as summary.json holds it, and B - A
  const nlohmann::json a = summary("arm-first"), b = summary("base-first");
  const auto m = metrics("c");
  for (const char* key : {"min_clearance_m", "contacts", "time_unsafe_s", "reaction_latency_s",
                          "base_travel_m", "intrusions", "pings"}) {
    ASSERT_TRUE(m.count({key, "A"}) && m.count({key, "B"})) << key;
    EXPECT_DOUBLE_EQ(std::stod(m.at({key, "A"}).first), a[key].get<double>()) << key;
    EXPECT_DOUBLE_EQ(std::stod(m.at({key, "B"}).first), b[key].get<double>()) << key;
    EXPECT_NEAR(std::stod(m.at({key, "B"}).second), b[key].get<double>() - a[key].get<double>(),
                1e-12)
        << key;
  }
  // null in both (no contact in either run): n/a, no difference
  EXPECT_EQ(m.at({"first_contact_s", "B"}).first, "");
  EXPECT_EQ(m.at({"first_contact_s", "B"}).second, "");
  EXPECT_EQ(m.count({"seed", "A"}), 0u);  // not a metric

  // the markdown shows the same numbers rounded: base-first keeps 0.0403 m more clearance
  const std::string md = test_support::read(dir_ / "c" / "compare.md");
  EXPECT_NE(md.find("| min_clearance_m | m | 0.2422 | 0.2825 | +0.0403 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| intrusions |  | 2 | 3 | +1 |"), std::string::npos) << md;
  // units from the key's suffix: a percentage is marked as one
  EXPECT_NE(md.find("| intimate_space_time_pct | % | "), std::string::npos) << md;

  // the actuator events are events.csv's rows, time for time, in each run's order
  const core::CsvTable events = table(dir_ / "c" / "compare-events.csv");
  for (const auto& [label, run_dir] : {std::pair{"A", "arm-first"}, {"B", "base-first"}}) {
    const core::CsvTable own = table(dir_ / run_dir / "events.csv");
    std::vector<std::string> expected, got;
    for (const auto& row : own.rows) expected.push_back(row[0]);
    for (const auto& row : events.rows) {
      if (row[2] == label && row[3] == "at" && row[0] != "intrusion" && row[0] != "contact") {
        got.push_back(row[4]);
      }
    }
    std::sort(got.begin(), got.end(), [](const std::string& x, const std::string& y) {
      return std::stod(x) < std::stod(y);
    });
    EXPECT_EQ(got, expected) << label;
  }
  // first arm tilt: arm-first at 1.601922 s, base-first at 2.121922 s (events.csv)
  EXPECT_NE(md.find("| arm tilt 1 | 1.601922 (117/128) | 2.121922 (117/128) | +0.520 |"),
            std::string::npos)
      << md;
  // the first intrusion is where clearance first drops below 0.5 m in trace.csv
  EXPECT_NE(md.find("| intrusion 1 |"), std::string::npos) << md;

  if (r.err.find("not installed") != std::string::npos) GTEST_SKIP() << "no gnuplot";
  for (const char* stem : {"paths", "clearance", "reaction"}) {
    EXPECT_TRUE(test_support::is_png(dir_ / "c" / (std::string(stem) + ".png"))) << stem;
    EXPECT_TRUE(test_support::is_gnuplot_svg(dir_ / "c" / (std::string(stem) + ".svg"))) << stem;
    EXPECT_NE(md.find(std::string("](") + stem + ".png)"), std::string::npos) << stem;
  }
}

TEST_F(CompareCli, ARunAgainstItselfDiffersInNothing) {
  const Result r = run("compare arm-first arm-first --out c");
  ASSERT_EQ(r.status, 0) << r.err;
  const core::CsvTable m = table(dir_ / "c" / "compare.csv");
  ASSERT_GT(m.rows.size(), 20u);
  for (const auto& row : m.rows) {
    if (row[3].empty()) {
      EXPECT_EQ(row[4], "") << row[0];  // null: no difference either
    } else {
      EXPECT_EQ(std::stod(row[4]), 0.0) << row[0];
    }
  }
  const core::CsvTable e = table(dir_ / "c" / "compare-events.csv");
  ASSERT_GT(e.rows.size(), 10u);
  for (const auto& row : e.rows) {
    EXPECT_EQ(row[3], "at") << row[0] << " " << row[1];
    EXPECT_EQ(row[6], "0.000000") << row[0] << " " << row[1];
  }
}

TEST_F(CompareCli, ARunWithoutGroundTruthIsNotApplicableNotACrash) {
  // a lab run without a track: null clearance metrics, empty clearance and person cells
  fs::copy(dir_ / "arm-first", dir_ / "lab", fs::copy_options::recursive);
  nlohmann::ordered_json s =
      nlohmann::ordered_json::parse(test_support::read(dir_ / "lab" / "summary.json"));
  for (const char* key : {"min_clearance_m", "min_arm_clearance_m", "contacts", "contact_time_s",
                          "time_unsafe_s", "reaction_latency_s", "intrusions"}) {
    s[key] = nullptr;
  }
  s["runner"] = "lab";
  test_support::write(dir_ / "lab" / "summary.json", s.dump(2) + "\n");
  const core::CsvTable trace = table(dir_ / "lab" / "trace.csv");
  std::string blanked;
  for (size_t i = 0; i < trace.header.size(); ++i) blanked += (i ? "," : "") + trace.header[i];
  blanked += "\n";
  for (const auto& row : trace.rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      const bool unknown = i >= 18;  // clearance_m, arm_clearance_m, h1_x_m, h1_y_m
      blanked += (i ? "," : "") + (unknown ? std::string() : row[i]);
    }
    blanked += "\n";
  }
  test_support::write(dir_ / "lab" / "trace.csv", blanked);

  const Result r = run("compare arm-first lab --scenario '" + scenario() + "' --out c");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string md = test_support::read(dir_ / "c" / "compare.md");
  EXPECT_NE(md.find("| min_clearance_m | m | 0.2422 | n/a | n/a |"), std::string::npos) << md;
  EXPECT_NE(md.find("| intrusion 1 |"), std::string::npos) << md;
  const core::CsvTable e = table(dir_ / "c" / "compare-events.csv");
  int unknown = 0;
  for (const auto& row : e.rows) {
    if (row[2] != "B") continue;
    const bool ground_truth = row[0] == "intrusion" || row[0] == "contact";
    EXPECT_EQ(row[3], ground_truth ? "unknown" : "at") << row[0] << " " << row[1];
    unknown += ground_truth;
  }
  EXPECT_GT(unknown, 0);
  if (r.err.find("not installed") != std::string::npos) GTEST_SKIP() << "no gnuplot";
  for (const char* stem : {"paths", "clearance", "reaction"}) {
    EXPECT_TRUE(test_support::is_png(dir_ / "c" / (std::string(stem) + ".png"))) << stem;
  }
  // the unknown person has no path: only A's person is drawn, B's is named as not tracked
  EXPECT_NE(test_support::read(dir_ / "c" / "paths.gp").find("person not tracked"),
            std::string::npos);
}

TEST_F(CompareCli, BadRunDirectoriesExitTwoNamingTheFileAndWriteNothing) {
  fs::copy(dir_ / "arm-first", dir_ / "broken", fs::copy_options::recursive);
  std::string trace = test_support::read(dir_ / "broken" / "trace.csv");
  const size_t line3 = trace.find('\n', trace.find('\n') + 1) + 1;
  trace.replace(line3, 4, "0.0x");
  test_support::write(dir_ / "broken" / "trace.csv", trace);
  fs::copy(dir_ / "arm-first", dir_ / "badjson", fs::copy_options::recursive);
  test_support::write(dir_ / "badjson" / "summary.json",
                      "{\n  \"scenario\": \"paper-s1\",\n  x\n}\n");
  fs::copy(dir_ / "arm-first", dir_ / "noevents", fs::copy_options::recursive);
  fs::remove(dir_ / "noevents" / "events.csv");
  const Result other = run(fmt::format(
      "run '{}' --out s2", (test_support::source_dir() / "scenarios" / "paper-s2.yaml").string()));
  ASSERT_EQ(other.status, 0) << other.err;

  const std::vector<std::pair<std::string, std::string>> cases = {
      {"compare arm-first nowhere --out c", "nowhere: no such run directory"},
      {"compare arm-first broken --out c", "broken/trace.csv:3:1: column 't_s'"},
      {"compare badjson arm-first --out c", "badjson/summary.json:3:3: not JSON"},
      {"compare arm-first noevents --out c", "noevents/events.csv: cannot be read"},
      {"compare arm-first s2 --out c", "s2/summary.json: the run is of scenario 'paper-s2'"},
      {"compare arm-first --out c", "runs: At least 2 required"},
      {"compare arm-first base-first --scenario '" +
           (test_support::source_dir() / "scenarios" / "paper-s2.yaml").string() + "' --out c",
       "paper-s2.yaml: scenario 'paper-s2', but arm-first/summary.json says the run is of "
       "'paper-s1'"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "c")) << args;
  }
  EXPECT_NE(run("compare arm-first s2 --out c").err.find("--force-different"), std::string::npos);
  // different scenarios on purpose
  const Result forced = run("compare arm-first s2 --force-different --out c");
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_TRUE(fs::exists(dir_ / "c" / "compare.md"));
}

}  // namespace
}  // namespace hribench
