// The reproduction commands as a user runs them: exit status, what they print, what they
// write, and what they do without gnuplot.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace hribench {
namespace {

namespace fs = std::filesystem;

using Result = test_support::CommandResult;

class ReproCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test_support::fresh_dir("cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `hribench ARGS` in the scratch folder; `env` is put before it (e.g. "PATH=/x").
  Result run(const std::string& args, const std::string& env = "") {
    return test_support::run_in(dir_, env + " '" HRIBENCH_EXE "' " + args);
  }
  std::string table3() const {
    return (test_support::source_dir() / "data" / "paper-table3.csv").string();
  }
  fs::path dir_;
};

// a PATH on which no gnuplot can be found (the commands need nothing else from it)
constexpr const char* kNoGnuplot = "PATH=/nonexistent-hribench-path";

TEST_F(ReproCli, DriveTable3WritesTheTableAndSaysSoWithoutGnuplot) {
  const Result r = run("drive --table3 --out t3", kNoGnuplot);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not installed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "t3" / "table3.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "t3" / "table3.gp"));
  EXPECT_TRUE(fs::exists(dir_ / "t3" / "table3-curve.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "t3" / "table3.png"));
  EXPECT_NE(r.out.find("largest |diff| 1.28 cm"), std::string::npos) << r.out;
}

TEST_F(ReproCli, DriveTable3DrawsItsFigureWithGnuplot) {
  const Result r = run("drive --table3 --out t3");
  ASSERT_EQ(r.status, 0) << r.err;
  if (r.err.find("not installed") != std::string::npos) GTEST_SKIP() << "no gnuplot";
  EXPECT_TRUE(test_support::is_png(dir_ / "t3" / "table3.png"));
  EXPECT_TRUE(test_support::is_gnuplot_svg(dir_ / "t3" / "table3.svg"));
}

TEST_F(ReproCli, DriveOnePrimitivePrintsDistanceAndHeading) {
  const Result r = run("drive --primitive +N --ms 2000");
  ASSERT_EQ(r.status, 0) << r.err;
  // 0.2045 m/s x (2 s - 0.079 s) = 39.28 cm along Table I's 210 deg
  EXPECT_NE(r.out.find("moved 39.28 cm at heading 210.0 deg"), std::string::npos) << r.out;
}

TEST_F(ReproCli, BadArgumentsExitTwoAndWriteNothing) {
  for (const std::string args :
       {"drive --primitive +Q --ms 100 --out x", "drive --primitive +N", "drive --table3 --ms 5",
        "drive --primitive -L --ms -3", "drive", "coverage --radius-m 0 --out x",
        "coverage --clearance-m -1 --out x", "calibrate missing.csv --out x",
        "demo --scenarios nowhere --out x"}) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("hribench: ", 0), 0u) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "x")) << args;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << args;
  }
}

TEST_F(ReproCli, MalformedCsvNamesFileLineColumnAndWritesNothing) {
  test_support::write(dir_ / "bad.csv", "dt_ms,dd_cm,note\n2000,38,ok\n2500,5o.5,typo\n");
  const Result r = run("calibrate bad.csv --out x");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.csv:3:6: column 'dd_cm': '5o.5' is not a number"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  test_support::write(dir_ / "cols.csv", "time_ms,dd_cm\n2000,38\n");
  const Result c = run("calibrate cols.csv --out x");
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("cols.csv:1:1: no column 'dt_ms'"), std::string::npos) << c.err;
}

TEST_F(ReproCli, CalibrateJsonIsExactlyOneObjectWithTheFit) {
  const Result r = run("calibrate '" + table3() + "' --json --out cal");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // throws on anything but one value
  ASSERT_TRUE(j.is_object());
  EXPECT_NEAR(j["speed_cm_per_ms"].get<double>(), 0.0204483, 1e-7);
  EXPECT_NEAR(j["intercept_cm"].get<double>(), -1.62356, 1e-5);
  EXPECT_NEAR(j["lag_ms"].get<double>(), 79.40, 0.01);
  EXPECT_NEAR(j["mean_ratio_cm_per_ms"].get<double>(), 0.0198698, 1e-7);
  EXPECT_NEAR(j["rms_residual_cm"].get<double>(), 0.69498, 1e-4);
  EXPECT_TRUE(fs::exists(dir_ / "cal" / "calibration.json"));
  EXPECT_TRUE(fs::exists(dir_ / "cal" / "calibration-data.csv"));
}

TEST_F(ReproCli, CalibratePrintsTheScenarioKeys) {
  const Result r = run("calibrate '" + table3() + "' --out cal");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("platform:\n  top_speed_mps: 0.2045"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("spin_up_tau_s: 0.0794"), std::string::npos) << r.out;
}

TEST_F(ReproCli, CoverageJsonAtTheSafeDistance) {
  const Result r = run("coverage --json --out cov");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  // six gaps of 2 x 6.812 deg (tests/repro/coverage_test.cpp derives them by hand)
  EXPECT_NEAR(j["covered_fraction"].get<double>(), 1.0 - 6 * 13.6246 / 360.0, 1e-5);
  EXPECT_NEAR(j["largest_gap_deg"].get<double>(), 13.6246, 1e-3);
  EXPECT_DOUBLE_EQ(j["clearance_m"].get<double>(), 0.5);
  EXPECT_TRUE(fs::exists(dir_ / "cov" / "coverage-grid.dat"));
}

TEST_F(ReproCli, DemoWithoutGnuplotWritesDataAndScriptsAndNamesThem) {
  const Result r = run(
      "demo --scenarios '" + (test_support::source_dir() / "scenarios").string() + "' --out demo",
      kNoGnuplot);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("gnuplot is not installed"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("demo/summary.md"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("demo/paper-s1-compare.gp"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir_ / "demo" / "paper-s2-base-first" / "trace.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "demo" / "paper-s2-base-first" / "paths.gp"));
  EXPECT_FALSE(fs::exists(dir_ / "demo" / "paper-s2-base-first" / "paths.png"));
  EXPECT_TRUE(fs::exists(dir_ / "demo" / "theory" / "theory.csv"));
  // summary.md links the six replay pages, relative to its folder, and each is there
  const std::string md = test_support::read(dir_ / "demo" / "summary.md");
  for (const char* page : {"paper-s1-arm-first/replay.html", "paper-s1-base-first/replay.html",
                           "paper-s1-compare.html", "paper-s2-arm-first/replay.html",
                           "paper-s2-base-first/replay.html", "paper-s2-compare.html"}) {
    const std::string link = std::string("- [") + page + "](" + page + ")\n";
    EXPECT_NE(md.find(link), std::string::npos) << link << md;
    EXPECT_TRUE(fs::exists(dir_ / "demo" / page)) << page;
  }
}

TEST_F(ReproCli, FiguresOfARunDirectoryAreTheDemosBytes) {
  const std::string scenarios = (test_support::source_dir() / "scenarios").string();
  ASSERT_EQ(run("demo --scenarios '" + scenarios + "' --out demo", kNoGnuplot).status, 0);
  ASSERT_EQ(run("run '" + scenarios + "/paper-s1.yaml' --algorithm base-first --out r").status, 0);
  const Result f =
      run("figures r --scenario '" + scenarios + "/paper-s1.yaml' --out f", kNoGnuplot);
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.out.find("f/paths.gp and its data (no image)"), std::string::npos) << f.out;
  const Result in_place = run("figures r --scenario '" + scenarios + "/paper-s1.yaml'", kNoGnuplot);
  ASSERT_EQ(in_place.status, 0) << in_place.err;
  const fs::path demo = dir_ / "demo" / "paper-s1-base-first";
  for (const char* name : {"paths.gp", "clearance.gp", "reaction.gp", "steps.csv", "motion.csv",
                           "circles.csv", "cones.csv", "trace.csv"}) {
    const std::string want = test_support::read(demo / name);
    ASSERT_FALSE(want.empty()) << name;
    EXPECT_EQ(test_support::read(dir_ / "f" / name), want) << name;
    EXPECT_EQ(test_support::read(dir_ / "r" / name), want) << name;
  }
}

TEST_F(ReproCli, FiguresOfBadInputExitTwoAndWriteNothing) {
  const std::string s1 = (test_support::source_dir() / "scenarios" / "paper-s1.yaml").string();
  const std::string s2 = (test_support::source_dir() / "scenarios" / "paper-s2.yaml").string();
  ASSERT_EQ(run("run '" + s1 + "' --out r").status, 0);
  // a bad number in the first row's robot_x_m (line 2, after "0.00,")
  std::string trace = test_support::read(dir_ / "r" / "trace.csv");
  const size_t row = trace.find('\n') + 1;
  trace[row + 5] = 'z';
  fs::create_directories(dir_ / "bad");
  fs::copy_file(dir_ / "r" / "summary.json", dir_ / "bad" / "summary.json");
  fs::copy_file(dir_ / "r" / "events.csv", dir_ / "bad" / "events.csv");
  test_support::write(dir_ / "bad" / "trace.csv", trace);
  // a trace cut at a row boundary, after 1000 of its 2001 rows (t_s 0.00 to 9.99 of 20 s): a
  // well-formed file, refused only because summary.json says the run lasted longer
  fs::create_directories(dir_ / "cut");
  for (const char* name : {"summary.json", "events.csv", "missed_pings.csv"}) {
    fs::copy_file(dir_ / "r" / name, dir_ / "cut" / name);
  }
  const std::string whole = test_support::read(dir_ / "r" / "trace.csv");
  size_t end = 0;
  for (int line = 0; line < 1001; ++line) end = whole.find('\n', end) + 1;
  test_support::write(dir_ / "cut" / "trace.csv", whole.substr(0, end));
  const std::string cut_message =
      "cut/trace.csv:1001:1: the trace ends at t_s 9.99, but the run lasted 20 s (summary.json "
      "duration_s): the file is cut short";
  struct Case {
    std::string args, message;
  };
  for (const Case& c : std::vector<Case>{
           {"figures bad --scenario '" + s1 + "' --out x",
            "bad/trace.csv:2:6: column 'robot_x_m': "},
           {"figures r --scenario '" + s2 + "' --out x",
            "scenario 'paper-s2', but r/summary.json says the run is of 'paper-s1'"},
           {"figures nowhere --scenario '" + s1 + "' --out x", "nowhere: not a run directory"},
           {"figures r --out x", "--scenario is required"},
           {"figures cut --scenario '" + s1 + "' --out x", cut_message},
           {"view cut --out x", cut_message},
           {"compare r cut --out x", cut_message},
       }) {
    const Result r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "x")) << c.args;
  }
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "paths.gp"));
  EXPECT_FALSE(fs::exists(dir_ / "cut" / "paths.gp"));
  EXPECT_FALSE(fs::exists(dir_ / "r" / "paths.gp"));
}

}  // namespace
}  // namespace hribench
