// The worst run of each algorithm and grid point, picked from hand-made rows, and the
// report section that links their replays.
#include <gtest/gtest.h>

#include "hribench/sweep/worst_runs.h"
#include "tiny_sweep.h"

namespace hribench::sweep {
namespace {

using test_support::tiny_sweep;

/// A row of the tiny sweep (1 point, 2 algorithms: run_id % 2 is the algorithm).
ResultRow row(size_t run_id, double min_clearance_m) {
  ResultRow r;
  r.run_id = run_id;
  r.point_id = 0;
  r.seed = 100 + run_id / 2;
  r.summary.min_clearance_m = min_clearance_m;
  return r;
}

TEST(WorstRuns, PicksTheLowestClearancePerAlgorithm) {
  const Sweep s = tiny_sweep();
  // arm-first: runs 0, 2, 4, 6; base-first: 1, 3, 5, 7 (rows in no particular order)
  const std::vector<ResultRow> rows = {row(6, 0.30),  row(1, 0.50), row(2, 0.10), row(0, 0.20),
                                       row(3, -0.05), row(4, 0.15), row(7, 0.40), row(5, 0.00)};
  const std::vector<WorstRun> w = select_worst_runs(s, rows);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].algorithm, 0u);
  EXPECT_EQ(w[0].run_id, 2u);
  EXPECT_EQ(w[0].seed, 101u);
  EXPECT_DOUBLE_EQ(w[0].min_clearance_m, 0.10);
  EXPECT_EQ(w[1].algorithm, 1u);
  EXPECT_EQ(w[1].run_id, 3u);
  EXPECT_DOUBLE_EQ(w[1].min_clearance_m, -0.05);
}

TEST(WorstRuns, TiesGoToTheLowestRunId) {
  const Sweep s = tiny_sweep();
  const std::vector<WorstRun> w =
      select_worst_runs(s, {row(6, 0.10), row(4, 0.10), row(2, 0.10), row(0, 0.25)});
  ASSERT_EQ(w.size(), 1u);  // no base-first rows: that cell is left out
  EXPECT_EQ(w[0].algorithm, 0u);
  EXPECT_EQ(w[0].run_id, 2u);
}

TEST(WorstRuns, NoRowsNoWorstRunsAndNoSection) {
  const Sweep s = tiny_sweep();
  EXPECT_TRUE(select_worst_runs(s, {}).empty());
  EXPECT_EQ(worst_runs_section(s, {}), "");
}

TEST(WorstRuns, FolderIsNamedForAlgorithmAndPoint) {
  const Sweep s = tiny_sweep();
  EXPECT_EQ(worst_run_dir(s, WorstRun{1, 0, 3, 7, 0.0}).generic_string(), "worst/base-first-p0");
  EXPECT_EQ(worst_run_dir(s, WorstRun{0, 12, 3, 7, 0.0}).generic_string(), "worst/arm-first-p12");
}

TEST(WorstRuns, SectionLinksEachReplayWithClearanceRunAndSeed) {
  const Sweep s = tiny_sweep();
  const std::string md =
      worst_runs_section(s, {WorstRun{0, 0, 2, 101, 0.1}, WorstRun{1, 0, 3, 101, -0.05}});
  EXPECT_EQ(md.rfind("## Worst runs\n\n", 0), 0u);
  EXPECT_NE(md.find("| arm-first | 0 | 0.100 | 2 | 101 | "
                    "[worst/arm-first-p0](worst/arm-first-p0/replay.html) |\n"),
            std::string::npos);
  EXPECT_NE(md.find("| base-first | 0 | -0.050 | 3 | 101 | "
                    "[worst/base-first-p0](worst/base-first-p0/replay.html) |\n"),
            std::string::npos);
  EXPECT_TRUE(md.ends_with("|\n\n"));
}

}  // namespace
}  // namespace hribench::sweep
