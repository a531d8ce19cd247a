// Running sweeps into directories: thread counts, shards and merge, and resuming from a
// damaged or partial results.csv give the bytes of one uninterrupted sweep.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "hribench/sweep/expansion.h"
#include "hribench/sweep/merge.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/runner.h"
#include "hribench/sweep/spec.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace hribench::sweep {
namespace {

using test_support::read;
using test_support::source_dir;

void write(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// A fresh folder for one test, removed afterwards.
class SweepRun : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("hribench-sweep-run-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    sweep_ = load_sweep_file((source_dir() / "tests/sweep/data/small.yaml").string());
    replicates_ = expand_sweep(sweep_);
  }
  void TearDown() override { fs::remove_all(root_); }

  SweepOutcome run(const std::string& name, int jobs, Shard shard = {}, bool report = false) {
    SweepOptions o;
    o.out_dir = root_ / name;
    o.jobs = jobs;
    o.shard = shard;
    o.report = report;
    return run_sweep(sweep_, replicates_, o);
  }

  fs::path root_;
  Sweep sweep_;
  std::vector<Replicate> replicates_;
};

TEST_F(SweepRun, ResultsDoNotDependOnTheThreadCount) {
  const SweepOutcome one = run("j1", 1);
  const SweepOutcome two = run("j2", 2);
  EXPECT_TRUE(one.complete);
  EXPECT_EQ(one.ran, 36u);
  EXPECT_EQ(two.jobs, 2);
  const std::string a = read(root_ / "j1/results.csv");
  EXPECT_EQ(a, read(root_ / "j2/results.csv"));
  // a header and 36 rows, in run_id order
  std::istringstream lines(a);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("run_id,point_id,algorithm,seed,humans[0].path[0].speed_mps,", 0), 0u);
  for (int id = 0; id < 36; ++id) {
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line.rfind(std::to_string(id) + ",", 0), 0u) << line;
  }
  EXPECT_FALSE(std::getline(lines, line));
}

TEST_F(SweepRun, RowsMatchSingleRunsOfTheSameScenario) {
  run("j2", 2);
  const ResultsFile f = read_results_file(root_ / "j2/results.csv", sweep_, false);
  ASSERT_EQ(f.rows.size(), 36u);
  // run 13 is replicate 6 (point 1) under base-first; rerun it alone
  const core::RunOutput alone = run_one(sweep_, replicates_, 13);
  EXPECT_EQ(alone.algorithm, "base-first");
  EXPECT_EQ(result_csv_line(sweep_, f.rows[13]),
            result_csv_line(sweep_, make_result_row(sweep_, 13, replicates_[6], alone)));
  EXPECT_EQ(f.rows[13].point_id, 1u);
  EXPECT_EQ(f.rows[13].summary.pings, alone.summary.pings);
}

TEST_F(SweepRun, ShardsMergeIntoTheUnshardedSweep) {
  run("whole", 2, {}, /*report=*/true);
  std::vector<fs::path> shards;
  size_t total = 0;
  for (size_t k = 1; k <= 4; ++k) {
    const std::string name = "shard" + std::to_string(k);
    total += run(name, 1, Shard{k, 4}).shard_runs;
    shards.push_back(root_ / name);
  }
  EXPECT_EQ(total, 36u);
  merge_sweep_dirs(shards, root_ / "merged");
  for (const char* f :
       {"results.csv", "sweep.expanded.yaml", "report.md", "stats.csv", "paired.csv"}) {
    EXPECT_EQ(read(root_ / "whole" / f), read(root_ / "merged" / f)) << f;
  }
  // a shard's expanded file says which shard it is
  EXPECT_NE(read(root_ / "shard2/sweep.expanded.yaml").find("shard: 2/4"), std::string::npos);
}

TEST_F(SweepRun, MergeRefusesOverlapsAndGaps) {
  run("a", 1, Shard{1, 2});
  run("b", 1, Shard{2, 2});
  EXPECT_THROW(merge_sweep_dirs({root_ / "a"}, root_ / "m"), ResultsError);
  EXPECT_THROW(merge_sweep_dirs({root_ / "a", root_ / "a"}, root_ / "m"), ResultsError);
  EXPECT_FALSE(fs::exists(root_ / "m"));
  EXPECT_NO_THROW(merge_sweep_dirs({root_ / "b", root_ / "a"}, root_ / "m", false));
}

TEST_F(SweepRun, ResumeDropsATornRowAndFinishesTheSameFile) {
  run("whole", 2);
  const std::string whole = read(root_ / "whole/results.csv");
  // a sweep stopped after 10 rows (in completion order), the 11th cut in the middle of a
  // write, as a power cut can leave it
  run("part", 2);
  const std::string all = read(root_ / "part/results.csv");
  std::vector<std::string> lines;
  std::istringstream in(all);
  for (std::string l; std::getline(in, l);) lines.push_back(l + "\n");
  std::string partial = lines[0];
  for (int i : {5, 2, 9, 1, 30, 7, 3, 8, 12, 20}) partial += lines[static_cast<size_t>(i)];
  partial += lines[4].substr(0, lines[4].size() / 2);
  write(root_ / "part/results.csv", partial);

  const SweepOutcome o = run("part", 2);
  EXPECT_TRUE(o.torn_row_dropped);
  EXPECT_EQ(o.resumed, 10u);
  EXPECT_EQ(o.ran, 26u);
  EXPECT_EQ(read(root_ / "part/results.csv"), whole);

  // once complete, running again does nothing and changes nothing
  const SweepOutcome again = run("part", 1);
  EXPECT_EQ(again.resumed, 36u);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(read(root_ / "part/results.csv"), whole);
}

TEST_F(SweepRun, DamageBeforeTheLastRowIsAnErrorNotASilentRerun) {
  run("d", 1);
  std::string text = read(root_ / "d/results.csv");
  const size_t third = text.find('\n', text.find('\n', text.find('\n') + 1) + 1);
  text.insert(third + 1, "garbage,row\n");
  write(root_ / "d/results.csv", text);
  try {
    run("d", 1);
    FAIL() << "no error";
  } catch (const ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("results.csv:4:"), std::string::npos) << e.what();
  }
  // nothing was changed
  EXPECT_EQ(read(root_ / "d/results.csv"), text);
}

TEST_F(SweepRun, ADirectoryOfAnotherSweepOrShardIsRefused) {
  run("x", 1, Shard{1, 2});
  EXPECT_THROW(run("x", 1, Shard{2, 2}), ResultsError);
  EXPECT_THROW(run("x", 1), ResultsError);
}

// A grid of lists (here faults) is a categorical axis: each group gets one tick, at its
// centre, named by the list's values, not by the flow YAML results.csv holds (whose
// quotes ended gnuplot's label string) and not once per algorithm.
TEST(SweepFigures, AGridOfListsIsLabelledOnceByItsValues) {
  const fs::path dir =
      fs::temp_directory_path() / ("hribench-sweep-figures-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Sweep sweep = parse_sweep(YAML::Load("name: labels\n"
                                             "algorithms: [arm-first, base-first]\n"
                                             "scenario:\n"
                                             "  name: labels\n"
                                             "  duration_s: 1\n"
                                             "  robot: {start: [0, 0], algorithm: arm-first}\n"
                                             "  humans: [{start: [2, 0]}]\n"
                                             "vary:\n"
                                             "  faults:\n"
                                             "    grid:\n"
                                             "      - []\n"
                                             "      - [{target: \"sonar[1]\", type: off}]\n"
                                             "      - [{target: \"servo[1]\", type: jam},\n"
                                             "         {target: \"servo[2]\", type: jam}]\n"),
                                  "labels.yaml", ".");
  SweepOptions o;
  o.out_dir = dir;
  o.jobs = 1;
  run_sweep(sweep, expand_sweep(sweep), o);
  const std::string gp = read(dir / "figures/min_clearance_m-vs-faults.gp");
  EXPECT_NE(gp.find("set xtics (\"none\" 0, \"sonar[1] off\" 1, "
                    "\"servo[1] jam + servo[2] jam\" 2) rotate by -20"),
            std::string::npos)
      << gp;
  EXPECT_EQ(gp.find("xtic("), std::string::npos) << gp;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hribench::sweep
