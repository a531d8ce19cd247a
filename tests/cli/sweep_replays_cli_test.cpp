// `hribench sweep --replays` and `merge --replays` as a user runs them: the worst run of
// every algorithm and grid point is run again into DIR/worst/, has the clearance the sweep
// recorded (a run is a pure function of its scenario, algorithm and seed), a replay page,
// and a link in report.md; without the flag nothing of that is written.
#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "hribench/controller/algorithms.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/spec.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace hribench::sweep {
namespace {

using test_support::fresh_dir;
using test_support::read;
using test_support::run_in;
using test_support::source_dir;

std::string small_sweep() {
  return (source_dir() / "tests/sweep/data/small.yaml").string();
}

/// Checks DIR/worst/ against DIR/results.csv: one folder per algorithm and grid point, each
/// with the lowest clearance of its cell, a replay page and a link in report.md.
void check_worst_runs(const fs::path& dir) {
  const Sweep s = load_sweep_file(small_sweep());
  const ResultsFile results = read_results_file(dir / "results.csv", s, false);
  ASSERT_EQ(results.rows.size(), s.num_runs());
  std::map<std::pair<std::string, size_t>, double> lowest;
  for (const auto& r : results.rows) {
    const auto key =
        std::make_pair(std::string(controller::algorithm_name(r.algorithm)), r.point_id);
    const auto it = lowest.find(key);
    const double c = r.summary.min_clearance_m;
    lowest[key] = it == lowest.end() ? c : std::min(it->second, c);
  }
  ASSERT_EQ(lowest.size(), 6u);  // 2 algorithms x 3 points
  const std::string report = read(dir / "report.md");
  EXPECT_NE(report.find("## Worst runs"), std::string::npos);
  size_t folders = 0;
  for (const auto& e : fs::directory_iterator(dir / "worst")) {
    (void)e;
    ++folders;
  }
  EXPECT_EQ(folders, 6u);
  for (const auto& [key, clearance_m] : lowest) {
    const std::string name = fmt::format("{}-p{}", key.first, key.second);
    const fs::path w = dir / "worst" / name;
    SCOPED_TRACE(name);
    ASSERT_TRUE(fs::exists(w / "summary.json"));
    EXPECT_TRUE(fs::exists(w / "trace.csv"));
    EXPECT_TRUE(fs::exists(w / "events.csv"));
    const std::string page = read(w / "replay.html");
    EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u) << page.substr(0, 40);
    const auto summary = nlohmann::json::parse(read(w / "summary.json"));
    // exactly the number the sweep recorded: the re-run is the same run
    EXPECT_EQ(summary.at("min_clearance_m").get<double>(), clearance_m);
    EXPECT_NE(report.find(fmt::format("](worst/{}/replay.html)", name)), std::string::npos);
  }
}

TEST(SweepReplaysCli, WorstRunOfEveryAlgorithmAndPointIsReplayedAndLinked) {
  const fs::path root = fresh_dir("sweep-replays");
  const auto r = run_in(root, std::string(HRIBENCH_BINARY) + " sweep " + small_sweep() +
                                  " --out out --jobs 2 --replays");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("out/worst: 6 replays of the worst runs"), std::string::npos) << r.out;
  check_worst_runs(root / "out");
}

TEST(SweepReplaysCli, WithoutTheFlagNothingOfItIsWritten) {
  const fs::path root = fresh_dir("sweep-no-replays");
  const auto r = run_in(
      root, std::string(HRIBENCH_BINARY) + " sweep " + small_sweep() + " --out out --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(root / "out/worst"));
  EXPECT_EQ(read(root / "out/report.md").find("Worst runs"), std::string::npos);
  EXPECT_EQ(r.out.find("worst"), std::string::npos);
}

TEST(SweepReplaysCli, ReplaysNeedTheReport) {
  const fs::path root = fresh_dir("sweep-replays-no-report");
  const auto r = run_in(root, std::string(HRIBENCH_BINARY) + " sweep " + small_sweep() +
                                  " --out out --no-report --replays");
  EXPECT_EQ(r.status, 2);  // bad arguments
  EXPECT_NE(r.err.find("--no-report excludes --replays"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root / "out"));
}

TEST(SweepReplaysCli, MergedShardsGetTheSameWorstRuns) {
  const fs::path root = fresh_dir("merge-replays");
  for (const char* k : {"1", "2"}) {
    const auto r =
        run_in(root, fmt::format("{} sweep {} --out s{} --jobs 2 --shard {}/2 --no-report",
                                 HRIBENCH_BINARY, small_sweep(), k, k));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const auto r =
      run_in(root, fmt::format("{} merge s1 s2 --out merged --replays", HRIBENCH_BINARY));
  ASSERT_EQ(r.status, 0) << r.err;
  check_worst_runs(root / "merged");
}

}  // namespace
}  // namespace hribench::sweep
