// Running searches: the same seed gives the same result on any number of threads; a search
// stopped part way and resumed leaves the very files of one run through.
#include "hribench/search/runner.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "hribench/search/report.h"
#include "hribench/sweep/results.h"
#include "test_support.h"

namespace hribench::search {
namespace {

using test_support::read;
using test_support::source_dir;
namespace fs = std::filesystem;

Search tiny() {
  return load_search_file((source_dir() / "tests/search/data/tiny.yaml").string());
}

std::vector<std::optional<double>> objectives(const std::vector<Case>& cases) {
  std::vector<std::optional<double>> v;
  for (const auto& c : cases) v.push_back(c.objective);
  return v;
}

TEST(SearchRun, SameSeedSameResultOnAnyNumberOfThreads) {
  const Search s = tiny();
  const SearchOutcome one = run_search_in_memory(s, 1);
  const SearchOutcome two = run_search_in_memory(s, 2);
  ASSERT_TRUE(one.complete);
  ASSERT_EQ(one.algorithms.size(), 1u);
  EXPECT_EQ(one.algorithms[0].cem.size(), 24u);
  EXPECT_EQ(one.algorithms[0].random.size(), 24u);
  EXPECT_EQ(one.ran, 48u);
  EXPECT_EQ(objectives(one.algorithms[0].cem), objectives(two.algorithms[0].cem));
  EXPECT_EQ(objectives(one.algorithms[0].random), objectives(two.algorithms[0].random));
  EXPECT_EQ(progress_csv(s, one), progress_csv(s, two));
  // another seed draws other cases
  Search other = s;
  other.study.seed = 4;
  EXPECT_NE(objectives(run_search_in_memory(other, 2).algorithms[0].cem),
            objectives(one.algorithms[0].cem));
}

TEST(SearchRun, WorstIsTheLeastObjectiveAndItsProgressNeverImproves) {
  const Search s = tiny();
  const SearchOutcome out = run_search_in_memory(s, 2);
  const AlgorithmSearch& as = out.algorithms[0];
  for (const auto& c : as.cem) {
    ASSERT_TRUE(c.objective);
    EXPECT_GE(*c.objective, *as.cem[as.worst_cem].objective);
  }
  // progress.csv: the worst so far can only fall (minimize), iteration by iteration
  const std::string csv = progress_csv(s, out);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "iteration,runs,cem_arm-first,random_arm-first");
  double last = 1e9;
  size_t pos = csv.find('\n') + 1;
  for (int k = 0; k < 3; ++k) {
    const size_t nl = csv.find('\n', pos);
    const std::string line = csv.substr(pos, nl - pos);
    EXPECT_EQ(line.substr(0, line.find(',', 2)), fmt::format("{},{}", k, 8 * (k + 1)));
    const size_t c2 = line.find(',', line.find(',') + 1);
    const double v = std::stod(line.substr(c2 + 1));
    EXPECT_LE(v, last);
    last = v;
    pos = nl + 1;
  }
  EXPECT_DOUBLE_EQ(last, *as.cem[as.worst_cem].objective);
}

TEST(SearchRun, StoppedAndResumedGivesTheSameFiles) {
  const Search s = tiny();
  const fs::path root = test_support::fresh_dir("search-resume");
  SearchOptions whole;
  whole.out_dir = root / "whole";
  whole.jobs = 2;
  const SearchOutcome w = run_search(s, whole);
  ASSERT_TRUE(w.complete);
  EXPECT_EQ(w.ran, 48u);

  SearchOptions part = whole;
  part.out_dir = root / "part";
  part.stop_after_runs = 13;  // the random search's 24 runs come first: this stops inside it
  const SearchOutcome p1 = run_search(s, part);
  EXPECT_FALSE(p1.complete);
  EXPECT_GE(p1.ran, 13u);
  part.stop_after_runs = 30;  // on into the CEM's iterations
  const SearchOutcome p2 = run_search(s, part);
  EXPECT_FALSE(p2.complete);
  EXPECT_EQ(p2.resumed, p1.ran);
  // a torn last row (a power cut in the middle of a write) is dropped
  {
    std::string text = read(part.out_dir / "runs.csv");
    text += "99,arm-fi";
    test_support::write(part.out_dir / "runs.csv", text);
  }
  part.stop_after_runs = 0;
  const SearchOutcome p3 = run_search(s, part);
  ASSERT_TRUE(p3.complete);
  EXPECT_TRUE(p3.torn_row_dropped);
  EXPECT_EQ(p3.resumed + p3.ran, 48u);
  EXPECT_EQ(read(part.out_dir / "runs.csv"), read(whole.out_dir / "runs.csv"));
  EXPECT_EQ(progress_csv(s, p3), progress_csv(s, w));

  write_search_outputs(whole.out_dir, s, w);
  write_search_outputs(part.out_dir, s, p3);
  for (const char* f : {"progress.csv", "report.md", "worst.yaml", "worst-arm-first.yaml",
                        "worst/summary.json", "worst/trace.csv"}) {
    EXPECT_EQ(read(part.out_dir / f), read(whole.out_dir / f)) << f;
  }
  // a directory of another search is refused before anything is written
  Search other = s;
  other.study.seed = 9;
  SearchOptions again = whole;
  EXPECT_THROW(run_search(other, again), sweep::ResultsError);
  fs::remove_all(root);
}

/// Degrees from `bearing_deg` to the nearest gap centre between two cones (0, 60, ... 300).
double off_gap_centre_deg(double bearing_deg) {
  const double r = std::fmod(std::fmod(bearing_deg, 60.0) + 60.0, 60.0);
  return std::min(r, 60.0 - r);
}

// The known answer: coverage reports six 13.6 deg gaps at the 0.5 m safe distance for a
// body of radius 0.2 m, centred between the cones; a person slower than the robot gets
// close only along one. The ten-seed comparison at the shipped budget is
// scripts/search-vs-random (docs/search.md); this is a smaller version of it.
TEST(SearchRun, FindsTheBlindGapBetweenConesAndBeatsRandomSearch) {
  Search s = load_search_file((source_dir() / "searches/blind-spot-gap.yaml").string());
  s.study.algorithms = {controller::AlgorithmId::kArmFirst};
  double cem_sum = 0.0, random_sum = 0.0;
  int cem_better = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    s.study.seed = seed;
    const SearchOutcome out = run_search_in_memory(s, 2);
    const AlgorithmSearch& as = out.algorithms[0];
    const Case& worst = as.cem[as.worst_cem];
    const sim::Vec2 start = worst.scenario.humans[0].start;
    const double bearing = std::atan2(start.y(), start.x()) * 180.0 / M_PI;
    EXPECT_LE(off_gap_centre_deg(bearing), 6.81) << "seed " << seed << ": bearing " << bearing;
    cem_sum += *worst.objective;
    random_sum += *as.random[as.worst_random].objective;
    cem_better += *worst.objective < *as.random[as.worst_random].objective ? 1 : 0;
  }
  EXPECT_LT(cem_sum, random_sum);
  EXPECT_GE(cem_better, 2);
  std::printf("mean worst min_clearance_m over 3 seeds: CEM %.4f, random %.4f\n", cem_sum / 3,
              random_sum / 3);
}

}  // namespace
}  // namespace hribench::search
