// The demo and its figures: every file a reader is told about exists, holds what it says,
// and the PNG and SVG files were really written by gnuplot.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hribench/core/csv.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/repro/demo.h"
#include "test_support.h"

namespace hribench::repro {
namespace {

constexpr controller::AlgorithmId kBoth[] = {controller::AlgorithmId::kArmFirst,
                                             controller::AlgorithmId::kBaseFirst};

class DemoTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new std::filesystem::path(test_support::fresh_dir("demo"));
    const std::filesystem::path src = test_support::source_dir() / "scenarios";
    scenarios_ =
        new std::vector<core::Scenario>{core::load_scenario_file((src / "paper-s1.yaml").string()),
                                        core::load_scenario_file((src / "paper-s2.yaml").string())};
    result_ = new DemoResult(run_demo(*scenarios_, {kBoth[0], kBoth[1]}, *out_));
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(*out_); }
  static std::filesystem::path* out_;
  static std::vector<core::Scenario>* scenarios_;
  static DemoResult* result_;
};
std::filesystem::path* DemoTest::out_ = nullptr;
std::vector<core::Scenario>* DemoTest::scenarios_ = nullptr;
DemoResult* DemoTest::result_ = nullptr;

void CheckWritesEveryRunDirectoryWithItsDataFiles(const std::filesystem::path* out_,
                                                  const DemoResult* result_) {
  ASSERT_EQ(result_->runs.size(), 4u);
  for (const char* name :
       {"paper-s1-arm-first", "paper-s1-base-first", "paper-s2-arm-first", "paper-s2-base-first"}) {
    const std::filesystem::path d = *out_ / name;
    for (const char* file :
         {"trace.csv", "summary.json", "events.csv", "steps.csv", "motion.csv", "circles.csv",
          "cones.csv", "paths.gp", "clearance.gp", "reaction.gp"}) {
      EXPECT_TRUE(std::filesystem::exists(d / file)) << (d / file);
    }
  }
  EXPECT_TRUE(std::filesystem::exists(*out_ / "paper-s1-compare.gp"));
  EXPECT_TRUE(std::filesystem::exists(*out_ / "paper-s2-compare.gp"));
}

TEST_F(DemoTest, FiguresAreRealPngAndSvgFromGnuplot) {
  if (!plot::gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  std::vector<plot::FigureFiles> all = result_->comparisons;
  for (const DemoRun& r : result_->runs) all.insert(all.end(), r.figures.begin(), r.figures.end());
  all.push_back(result_->table3_figure);
  all.push_back(result_->coverage_figure);
  all.push_back(result_->theory.figure);
  ASSERT_EQ(all.size(), 17u);
  for (const plot::FigureFiles& f : all) {
    EXPECT_TRUE(f.drawn) << f.script << ": " << f.problem;
    EXPECT_TRUE(test_support::is_png(f.png)) << f.png;
    EXPECT_TRUE(test_support::is_gnuplot_svg(f.svg)) << f.svg;
  }
}

void CheckSummaryMarkdownHasOneRowPerRunWithItsMetrics(const std::filesystem::path* out_,
                                                       const DemoResult* result_) {
  const std::string md = test_support::read(*out_ / "summary.md");
  for (const DemoRun& r : result_->runs) {
    // the row starts with scenario and algorithm and carries the run's minimum clearance
    const std::string row = "| " + r.output.scenario + " | " + r.output.algorithm + " | " +
                            fmt::format("{:.3f}", r.output.summary.min_clearance_m) + " |";
    EXPECT_NE(md.find(row), std::string::npos) << row;
  }
}

void CheckStepMarkersStartWhereThePersonStarts(const std::filesystem::path* out_) {
  // scenarios/paper-s1.yaml: the person starts at (1.13, 0.65), the robot at the origin
  const core::CsvTable steps =
      core::read_csv_file((*out_ / "paper-s1-arm-first" / "steps.csv").string());
  const size_t body = steps.require("body"), label = steps.require("label"),
               x = steps.require("x_m"), y = steps.require("y_m");
  bool person = false, robot = false;
  for (size_t i = 0; i < steps.rows.size(); ++i) {
    // each body's first marker is step 1 ("1", or "1–n" when it stood still from the start)
    const std::string& who = steps.rows[i][body];
    bool& seen = who == "h1" ? person : robot;
    if (seen) continue;
    seen = true;
    EXPECT_EQ(steps.rows[i][label].substr(0, 1), "1") << who;
    EXPECT_NEAR(steps.number(i, x), who == "h1" ? 1.13 : 0.0, 1e-4) << who;
    EXPECT_NEAR(steps.number(i, y), who == "h1" ? 0.65 : 0.0, 1e-4) << who;
  }
  EXPECT_TRUE(person);
  EXPECT_TRUE(robot);
}

// The person walks in along sensor 1's axis in scenario 1 and sensor 2's in scenario 2, so
// the cone drawn as fired at the first reaction is that sensor's and no other.
void CheckFiredConeIsTheSensorThePersonWalkedInto(const std::filesystem::path* out_) {
  const std::pair<const char*, int> cases[] = {{"paper-s1-arm-first", 1},
                                               {"paper-s2-base-first", 2}};
  for (const auto& [dir, sensor] : cases) {
    const core::CsvTable cones = core::read_csv_file((*out_ / dir / "cones.csv").string());
    const size_t s = cones.require("sensor"), fired = cones.require("fired");
    ASSERT_FALSE(cones.rows.empty()) << dir;
    for (size_t i = 0; i < cones.rows.size(); ++i) {
      EXPECT_EQ(cones.number(i, fired) != 0.0, cones.number(i, s) == sensor) << dir << " row " << i;
    }
  }
}

void CheckMotionCsvAgreesWithTheSummary(const DemoResult* result_) {
  // the arm column rises once per arm reaction, and the base is driven when it moves
  for (const DemoRun& r : result_->runs) {
    const core::CsvTable m = core::read_csv_file((r.dir / "motion.csv").string());
    const size_t arm = m.require("arm_reacting"), speed = m.require("base_speed_mps");
    int rises = 0;
    double fastest = 0.0;
    for (size_t i = 1; i < m.rows.size(); ++i) {
      rises += m.number(i, arm) > m.number(i - 1, arm) ? 1 : 0;
      fastest = std::max(fastest, m.number(i, speed));
    }
    EXPECT_LE(rises, r.output.summary.arm_reactions) << r.dir;
    EXPECT_GE(rises, 1) << r.dir;
    // top speed 0.2045 m/s on a primitive (DESIGN.md section 3), measured over 80 ms
    EXPECT_NEAR(fastest, 0.2045, 0.004) << r.dir;
  }
}

// One demo run per test process (each gtest case runs in its own process under ctest), so
// the data checks share one case and the figure check has its own.
TEST_F(DemoTest, WritesRunDirectoriesSummaryAndFigureData) {
  CheckWritesEveryRunDirectoryWithItsDataFiles(out_, result_);
  CheckSummaryMarkdownHasOneRowPerRunWithItsMetrics(out_, result_);
  CheckStepMarkersStartWhereThePersonStarts(out_);
  CheckFiredConeIsTheSensorThePersonWalkedInto(out_);
  CheckMotionCsvAgreesWithTheSummary(result_);
  // the paper beside the bench: Table III within 1.5 cm, the theory runs in their bands
  ASSERT_EQ(result_->table3.size(), 12u);
  for (const Table3Result& r : result_->table3) EXPECT_LE(std::abs(r.diff_cm), 1.5) << r.test;
  EXPECT_EQ(result_->theory.agreeing, static_cast<int>(result_->theory.rows.size()));
  EXPECT_NEAR(result_->coverage.covered_fraction, 0.7729, 1e-4);
  EXPECT_TRUE(std::filesystem::exists(*out_ / "table3" / "table3.csv"));
  EXPECT_TRUE(std::filesystem::exists(*out_ / "coverage" / "coverage.json"));
  EXPECT_TRUE(std::filesystem::exists(*out_ / "theory" / "theory.csv"));
}

}  // namespace
}  // namespace hribench::repro
