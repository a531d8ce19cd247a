// Declared parameters from the command line: `hribench algorithms` lists every algorithm
// with its table, `--param NAME=VALUE` changes a run (and keeps the output contract), and a
// bad parameter in a file or on the command line is exit status 2 with nothing written.
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace hribench {
namespace {

namespace fs = std::filesystem;
using Result = test_support::CommandResult;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;

class ParamsCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test_support::fresh_dir("params-cli"); }
  void TearDown() override { fs::remove_all(dir_); }
  Result run(const std::string& args) {
    return test_support::run_in(dir_, "'" HRIBENCH_EXE "' " + args);
  }
  static std::string scenario() {
    return (test_support::source_dir() / "scenarios" / "paper-s1.yaml").string();
  }
  fs::path dir_;
};

TEST_F(ParamsCli, AlgorithmsListsEveryAlgorithmWithItsParameters) {
  const Result r = run("algorithms");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("arm-first: Algorithm 1"));
  EXPECT_THAT(r.out, HasSubstr("base-first: Algorithm 2"));
  EXPECT_THAT(r.out, ContainsRegex("safe_distance_mm +default 500 +\\[20, 4000\\] mm"));
  EXPECT_THAT(r.out, ContainsRegex("arm_mapping +default geometric +geometric \\| paper"));
  // what each drives, as it declares (Algorithm::continuous_drive)
  EXPECT_THAT(r.out, HasSubstr("nearest-first: sweep all six, answer the nearest intrusion\n"
                               "  drives: threshold\n"));
  EXPECT_THAT(r.out, ContainsRegex("\nssm: [^\n]*\n  drives: continuous\n"));
  EXPECT_THAT(r.out, ContainsRegex("\npotential-field: [^\n]*\n  drives: continuous\n"));
}

TEST_F(ParamsCli, AlgorithmsColumnsFitTheLongestName) {
  // ssm's position_uncertainty_mm (23 characters) once pushed its line's columns out of
  // line: every parameter line's "default" and its range now start at the same columns,
  // with at least two spaces after the longest name
  const Result r = run("algorithms");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  size_t longest = 0, default_col = std::string::npos, range_col = std::string::npos;
  int lines = 0;
  while (std::getline(in, line)) {
    if (line.rfind("  ", 0) != 0 || line.find(" default ") == std::string::npos) continue;
    ++lines;
    const size_t name_end = line.find(' ', 2);
    longest = std::max(longest, name_end - 2);
    const size_t d = line.find(" default ") + 1;
    // the range starts after the default's column: at '[' or at a choice's first name
    const size_t value_end = line.find(' ', d + 8);
    const size_t range = line.find_first_not_of(' ', value_end);
    if (lines == 1) {
      default_col = d;
      range_col = range;
    }
    EXPECT_EQ(d, default_col) << line;
    EXPECT_EQ(range, range_col) << line;
    EXPECT_GE(d, name_end + 2) << line;
  }
  EXPECT_GT(lines, 20);     // five algorithms' parameters
  EXPECT_GT(longest, 18u);  // the case that used to misalign is in the listing
  EXPECT_EQ(default_col, 2 + longest + 2);
}

TEST_F(ParamsCli, AlgorithmsJsonHoldsTheSameTable) {
  const Result r = run("algorithms --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 5u);  // the paper's two first, then nearest-first, ssm, potential-field
  EXPECT_EQ(j[0]["name"], "arm-first");
  EXPECT_EQ(j[1]["name"], "base-first");
  EXPECT_EQ(j[0]["drives"], "threshold");
  EXPECT_EQ(j[2]["drives"], "threshold");   // nearest-first
  EXPECT_EQ(j[3]["drives"], "continuous");  // ssm
  EXPECT_EQ(j[4]["drives"], "continuous");  // potential-field
  const auto& p = j[0]["params"];
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0]["name"], "safe_distance_mm");
  EXPECT_EQ(p[0]["unit"], "mm");
  EXPECT_EQ(p[0]["default"], 500);
  EXPECT_EQ(p[0]["min"], 20);
  EXPECT_EQ(p[0]["max"], 4000);
  EXPECT_EQ(p[1]["name"], "arm_hold_ms");
  EXPECT_EQ(p[2]["name"], "base_hold_ms");
  EXPECT_EQ(p[3]["name"], "arm_mapping");
  EXPECT_EQ(p[3]["choices"], (nlohmann::json{"geometric", "paper"}));
  EXPECT_FALSE(p[0]["description"].get<std::string>().empty());
}

TEST_F(ParamsCli, ParamChangesTheRunAndKeepsTheOutputContract) {
  ASSERT_EQ(run("run '" + scenario() + "' --out base").status, 0);
  const Result r = run("run '" + scenario() + "' --param safe_distance_mm=800 --out far");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto first_event = [&](const char* d) {
    return test_support::read(dir_ / d / "events.csv").substr(0, 60);
  };
  // the arm answers sooner with a larger threshold, so the first event moves
  EXPECT_NE(first_event("base"), first_event("far"));
  // scored on the scenario's 0.5 m either way
  const auto summary = nlohmann::json::parse(test_support::read(dir_ / "far" / "summary.json"));
  EXPECT_EQ(summary["safe_distance_m"], 0.5);
  // and it says which values the algorithm ran with, the defaults filled in
  EXPECT_EQ(summary["params"]["safe_distance_mm"], 800);
  EXPECT_EQ(summary["params"]["arm_hold_ms"], 200);
  EXPECT_EQ(summary["params"]["arm_mapping"], 0);
  if (fs::exists(HRIBENCH_CHECKER)) {
    const Result c = test_support::run_in(dir_, "'" HRIBENCH_CHECKER "' far '" + scenario() + "'");
    EXPECT_EQ(c.status, 0) << c.out << c.err;
  }
}

TEST_F(ParamsCli, ParamWorksBeforeAndAfterTheScenario) {
  // before the positional: CLI11 must not take the scenario as a second value of --param
  const Result before =
      run("run --param safe_distance_mm=800 --param arm_hold_ms=100 '" + scenario() + "' --out b");
  ASSERT_EQ(before.status, 0) << before.err;
  const Result after =
      run("run '" + scenario() + "' --param safe_distance_mm=800 --param arm_hold_ms=100 --out a");
  ASSERT_EQ(after.status, 0) << after.err;
  EXPECT_EQ(test_support::read(dir_ / "b" / "events.csv"),
            test_support::read(dir_ / "a" / "events.csv"));
  ASSERT_EQ(run("run '" + scenario() + "' --out base").status, 0);
  EXPECT_NE(test_support::read(dir_ / "b" / "events.csv"),
            test_support::read(dir_ / "base" / "events.csv"));
}

TEST_F(ParamsCli, ABadParamIsExitStatusTwoWithTheValidNames) {
  const Result r = run("run '" + scenario() + "' --param safe_distance=800 --out x");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--param: unknown parameter 'safe_distance' of arm-first"));
  EXPECT_THAT(r.err, HasSubstr("did you mean 'safe_distance_mm'?"));
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  const Result range = run("run '" + scenario() + "' --param arm_hold_ms=70000 --out x");
  EXPECT_EQ(range.status, 2);
  EXPECT_THAT(range.err, HasSubstr("arm_hold_ms must be in [0, 60000] ms"));
}

TEST_F(ParamsCli, AnUnknownNameInTheFileIsAtItsLineAndColumn) {
  test_support::write(dir_ / "s.yaml",
                      "name: s\nduration_s: 1\nrobot:\n  start: [0, 0]\n  algorithm: base-first\n"
                      "  params:\n    base_hold: 300\nhumans:\n  - start: [2, 0]\n");
  const Result r = run("run s.yaml --out x");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("s.yaml:7:5: unknown key 'base_hold' in robot.params of "
                               "base-first (expected: safe_distance_mm, arm_hold_ms, "
                               "base_hold_ms, arm_mapping); did you mean 'base_hold_ms'?"));
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

}  // namespace
}  // namespace hribench
