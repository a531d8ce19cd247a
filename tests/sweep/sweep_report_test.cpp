// report.md sections on hand-made rows, against tables worked out by hand.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "hribench/sweep/report_markdown.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/spec.h"
#include "hribench/sweep/sweep_stats.h"
#include "tiny_sweep.h"

namespace hribench::sweep {
namespace {

using test_support::tiny_sweep;

/// arm-first: contacts in runs 0 and 3, clearance 0.2 m, 1.5 s unsafe, every intrusion
/// answered after 0.25 s. base-first: no contacts, clearance 0.3 m, 0.5 s unsafe, every
/// run with an unanswered intrusion and no latency. Values within a cell are constant,
/// so every bootstrap interval has zero width.
std::vector<ResultRow> hand_made_rows() {
  std::vector<ResultRow> rows;
  for (size_t rep = 0; rep < 4; ++rep) {
    for (size_t a = 0; a < 2; ++a) {
      ResultRow r;
      r.run_id = rep * 2 + a;
      core::Summary& s = r.summary;
      if (a == 0) {
        s.contacts = rep == 0 || rep == 3 ? 1 : 0;
        s.min_clearance_m = 0.2;
        s.time_unsafe_s = 1.5;
        s.reaction_latency_s = 0.25;
      } else {
        s.min_clearance_m = 0.3;
        s.time_unsafe_s = 0.5;
        s.unanswered_intrusions = 1;
      }
      rows.push_back(r);
    }
  }
  return rows;
}

TEST(ReportMarkdown, KeyMetricsSectionOfHandMadeRows) {
  const Sweep s = tiny_sweep();
  const std::string md = key_metrics_section(s, compute_sweep_stats(s, hand_made_rows()));
  // Wilson, z = 1.96: 2 of 4 is [0.15, 0.85]; 0 of 4 is [0, 0.9604/1.9604] = [0, 0.49];
  // 4 of 4 mirrors it. One point: no pooled "all" row.
  EXPECT_EQ(md,
            "## Key metrics by algorithm and grid point\n\nEstimate [95% interval].\n\n"
            "| point | algorithm | n | contact rate | min clearance (m) | contact time (s) | "
            "time unsafe (s) | reaction latency (s) | unanswered rate |\n"
            "|---|---|---|---|---|---|---|---|---|\n"
            "| 0 | arm-first | 4 | 0.50 [0.15, 0.85] | 0.200 [0.200, 0.200] | "
            "0.000 [0.000, 0.000] | 1.500 [1.500, 1.500] | 0.250 [0.250, 0.250] | "
            "0.00 [0.00, 0.49] |\n"
            "| 0 | base-first | 4 | 0.00 [0.00, 0.49] | 0.300 [0.300, 0.300] | "
            "0.000 [0.000, 0.000] | 0.500 [0.500, 0.500] | n/a | 1.00 [0.51, 1.00] |\n\n");
}

TEST(ReportMarkdown, SectionsThatDoNotApplyAreEmpty) {
  const Sweep s = tiny_sweep();
  EXPECT_EQ(what_varies_section(s), "");  // nothing varies
  EXPECT_EQ(grid_points_section(s), "");  // a single point
  EXPECT_EQ(figures_section({}), "");
}

}  // namespace
}  // namespace hribench::sweep
