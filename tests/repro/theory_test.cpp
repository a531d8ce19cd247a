// The head-on model of docs/theory.md: its constants by hand, its closed form against a
// brute-force minimum, and simulated runs inside its bands.
#include <cmath>

#include <gtest/gtest.h>

#include "hribench/repro/theory.h"

namespace hribench::repro {
namespace {

core::Scenario with(controller::AlgorithmId a) {
  core::Scenario s;
  s.robot.algorithm = a;
  return s;
}

TEST(TheoryModel, TimingConstantsByHand) {
  const ApproachModel base = approach_model(with(controller::AlgorithmId::kBaseFirst));
  // echo at D = 0.5 m and 20 C: 2 * 0.5 / 343.21 = 2.9137 ms; a ping with it:
  // 25 us setup + 10 us trigger + 200 us burst + 2913.7 us + 274 us conversion = 3.4227 ms
  const double c = 331.3 * std::sqrt(1.0 + 20.0 / 273.15);
  const double echo_s = 1.0 / c;
  EXPECT_NEAR(base.ping_s, 25e-6 + 10e-6 + 200e-6 + echo_s + 274e-6, 1e-9);
  EXPECT_NEAR(base.ping_s, 3.4227e-3, 1e-6);
  // a sweep: that ping, five silent ones (25 + 10 + 200 + 38000 + 232 us), the idle state
  // report (20 + 215 us) and the loop frame (190 us) = 196.18 ms
  EXPECT_NEAR(base.sweep_s, base.ping_s + 5 * 38467e-6 + 235e-6 + 190e-6, 1e-9);
  EXPECT_NEAR(base.sweep_s, 0.19618, 1e-5);
  // base-first: the rest of the ping, the state report, the wheel pin write
  EXPECT_NEAR(base.sense_to_base_s, 200e-6 + echo_s + 274e-6 + 235e-6 + 95e-6, 1e-9);
  // arm-first adds the arm command (43 + 218 us), its report, the 0.2 s hold, a re-measure
  const ApproachModel arm = approach_model(with(controller::AlgorithmId::kArmFirst));
  EXPECT_NEAR(arm.sense_to_base_s - base.sense_to_base_s, 261e-6 + 235e-6 + 0.2 + base.ping_s,
              1e-9);
}

TEST(TheoryModel, ClosedFormMinimumMatchesABruteForceSearch) {
  const ApproachModel m = approach_model(with(controller::AlgorithmId::kArmFirst));
  for (double v : {0.02, 0.1, 0.19}) {
    for (double start : {0.0, 0.3, 0.6}) {
      double lowest = m.safe_distance_m;
      for (double s = 0.0; s < 200.0; s += 1e-3) {
        lowest = std::min(lowest, approach_clearance_m(m, v, start, s));
      }
      EXPECT_NEAR(min_clearance_m(m, v, start), lowest, 1e-6) << v << " " << start;
    }
  }
  // a person at the base's own speed is never outrun: no minimum, contact comes
  EXPECT_TRUE(std::isinf(min_clearance_m(m, m.top_speed_mps, 0.0)));
  ASSERT_TRUE(contact_after_s(m, 0.4, 0.5));
  EXPECT_NEAR(approach_clearance_m(m, 0.4, 0.5, *contact_after_s(m, 0.4, 0.5)), 0.0, 1e-7);
}

TEST(TheoryModel, PersonFarFasterThanTheBaseClosesTheSafeDistanceAlmostUnopposed) {
  // at 1.6 m/s the person would cover D in D / v = 0.3125 s against a standing robot; the
  // base, never faster than V, delays contact but by less than running at V from the
  // crossing would: D / (v - V) = 0.357 s
  const ApproachModel m = approach_model(with(controller::AlgorithmId::kBaseFirst));
  const auto t = contact_after_s(m, 1.6, m.base_start_min_s());
  ASSERT_TRUE(t);
  EXPECT_GT(*t, 0.5 / 1.6);
  EXPECT_LT(*t, 0.5 / (1.6 - m.top_speed_mps));
}

TEST(TheoryVersusSimulation, SimulatedRunsLieInsideThePredictedBands) {
  const std::vector<TheoryRow> rows = compare_head_on(core::Scenario{}, {0.1, 0.18, 0.4, 1.2}, 3);
  ASSERT_EQ(rows.size(), 2u * 4u * 3u);
  for (const TheoryRow& r : rows) {
    EXPECT_TRUE(r.agrees) << controller::algorithm_name(r.algorithm) << " v " << r.v_mps
                          << " phase " << r.phase << ": sim min " << r.sim_min_clearance_m;
    // slower than the base: no contact; faster: contact
    EXPECT_EQ(r.sim_contact_after_s.has_value(), r.v_mps > 0.2045) << r.v_mps;
  }
}

}  // namespace
}  // namespace hribench::repro
