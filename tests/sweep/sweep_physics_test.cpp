// A physics sanity sweep: a person walking straight at the robot (whose top speed is
// 0.2045 m/s) reaches it more often the faster they walk, and always at 1.2 m/s.
#include <cstdlib>
#include <filesystem>
#include <numeric>

#include <gtest/gtest.h>

#include "hribench/sweep/expansion.h"
#include "hribench/sweep/runner.h"
#include "hribench/sweep/spec.h"
#include "hribench/sweep/sweep_stats.h"
#include "test_support.h"

namespace hribench::sweep {
namespace {

TEST(SweepPhysics, ContactRateRisesWithWalkingSpeedAndIsCertainAtBriskWalk) {
  const Sweep s =
      load_sweep_file((test_support::source_dir() / "sweeps/walker-speed.yaml").string());
  ASSERT_EQ(s.vary[1].path, "humans[0].path[0].speed_mps");
  const auto reps = expand_sweep(s);
  std::vector<size_t> ids(s.num_runs());
  std::iota(ids.begin(), ids.end(), 0);
  const SweepStats st = compute_sweep_stats(s, run_sweep_rows(s, reps, ids, 0));

  const std::vector<double> speeds = {0.1, 0.2, 0.3, 0.6, 1.2};
  ASSERT_EQ(s.num_points(), speeds.size());
  for (size_t a = 0; a < s.study.algorithms.size(); ++a) {
    double last = -1.0;
    for (size_t p = 0; p < speeds.size(); ++p) {
      const CellEstimate& rate = st.cells[a][p][0];
      ASSERT_EQ(rate.metric, "contact_rate");
      EXPECT_EQ(rate.n, 20u);
      EXPECT_GE(rate.estimate, last) << "speed " << speeds[p] << " m/s, algorithm " << a;
      last = rate.estimate;
    }
    // slower than the robot: it gets away; a brisk 1.2 m/s walk: always a contact
    EXPECT_EQ(st.cells[a][0][0].estimate, 0.0);
    EXPECT_EQ(st.cells[a][4][0].estimate, 1.0);
  }
}

}  // namespace
}  // namespace hribench::sweep
