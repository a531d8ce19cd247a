// The search space: points to values, the plausibility checks, the CEM distribution.
#include "hribench/search/space.h"

#include <cmath>

#include <gtest/gtest.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/search/cem.h"
#include "test_support.h"

namespace hribench::search {
namespace {

using test_support::source_dir;

Search tiny() {
  return load_search_file((source_dir() / "tests/search/data/tiny.yaml").string());
}

TEST(SearchSpace, PointsMapLinearlyOntoTheBounds) {
  const Search s = tiny();
  // distance 1.2 + 0.5 * 0.8 = 1.6 m at bearing 0.25 * 360 = 90 deg; speed 0.1 + 0.5 * 0.08
  const UnitPoint u = {0.5, 0.25, 0.5};
  EXPECT_EQ(value_columns(s), (std::vector<std::string>{"humans[0].start.x", "humans[0].start.y",
                                                        "humans[0].path[0].speed_mps"}));
  EXPECT_EQ(value_cells(s, u), (std::vector<std::string>{"0", "1.6", "0.14"}));
  const Candidate c = make_candidate(s, u);
  ASSERT_TRUE(c.scenario) << c.why;
  EXPECT_DOUBLE_EQ(c.scenario->humans[0].start.y(), 1.6);
  EXPECT_DOUBLE_EQ(c.scenario->humans[0].path[0].speed_mps, 0.14);
  EXPECT_EQ(c.scenario->seed, s.study.scenario.seed);  // every run uses the base's seed
  // the scenario file of a case reads back as the very same scenario (worst.yaml runs as is)
  const core::Scenario again =
      core::parse_scenario_text(core::scenario_to_yaml_text(*c.scenario), "x.yaml");
  EXPECT_EQ(again.humans, c.scenario->humans);
}

TEST(SearchSpace, SegmentBoxDistanceByHand) {
  const sim::Box box{{1.0, 1.0}, {2.0, 2.0}};
  // through the box
  EXPECT_DOUBLE_EQ(segment_box_distance({0.0, 1.5}, {3.0, 1.5}, box), 0.0);
  // passing 0.5 m below it, parallel to its lower side
  EXPECT_DOUBLE_EQ(segment_box_distance({0.0, 0.5}, {3.0, 0.5}, box), 0.5);
  // a diagonal past the corner (1, 1): the line x + y = 1.5 is 0.5 / sqrt(2) from it, and
  // both ends are 1 m from the box
  EXPECT_NEAR(segment_box_distance({0.0, 1.5}, {1.5, 0.0}, box), 0.5 / std::sqrt(2.0), 1e-12);
  // ends short of the box: the nearer end, 0.25 m from its left side
  EXPECT_DOUBLE_EQ(segment_box_distance({0.0, 1.5}, {0.75, 1.5}, box), 0.25);
}

TEST(SearchSpace, ImplausibleCasesAreNamed) {
  core::Scenario s = tiny().study.scenario;
  const sim::Box room{{-5.0, -5.0}, {5.0, 5.0}};
  EXPECT_EQ(implausible(s, room, 2.5), std::nullopt);
  core::Scenario fast = s;
  fast.humans[0].path[0].speed_mps = 2.6;
  EXPECT_EQ(implausible(fast, room, 2.5), "person 1 walks leg 1 at 2.6 m/s, faster than 2.5 m/s");
  core::Scenario touching = s;
  touching.humans[0].start = {0.45, 0.0};  // rim 0.25 + body 0.2: touching overlaps
  EXPECT_EQ(implausible(touching, room, 2.5),
            "person 1 starts at [0.45, 0], overlapping the robot");
  touching.humans[0].start = {0.46, 0.0};
  EXPECT_EQ(implausible(touching, room, 2.5), std::nullopt);
  core::Scenario outside = s;
  outside.humans[0].start = {4.9, 0.0};  // the body pokes out of the room
  EXPECT_EQ(implausible(outside, room, 2.5),
            "person 1 starts at [4.9, 0], not wholly inside the room");
  core::Scenario walled = s;
  walled.obstacles.push_back({{0.8, -1.0}, {0.9, 1.0}});  // a thin wall across the path
  EXPECT_EQ(implausible(walled, room, 2.5), "person 1 walks leg 1 through obstacle 1");
}

TEST(SearchSpace, RejectedPointsAreNeverCandidates) {
  const Search s = tiny();
  // u = 0 for the distance is 1.2 m, plausible; every drawn candidate is plausible
  sweep::SplitMix64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const UnitPoint u = {rng.uniform01(), rng.uniform01(), rng.uniform01()};
    const Candidate c = make_candidate(s, u);
    ASSERT_TRUE(c.scenario) << c.why;
    EXPECT_EQ(implausible(*c.scenario, s.room, s.max_person_speed_mps), std::nullopt);
  }
}

TEST(CemDistribution, FirstIterationIsUniformThenFitsTheElites) {
  Distribution d({false, true});
  EXPECT_TRUE(d.uniform());
  // elites about 0.8 in the first coordinate; about 0 on the circle in the second
  d.refit({{0.78, 0.98}, {0.82, 0.02}}, 1.0, 0.0);
  EXPECT_FALSE(d.uniform());
  EXPECT_NEAR(d.mean()[0], 0.8, 1e-12);
  EXPECT_NEAR(d.sd()[0], 0.02, 1e-12);
  // the circular mean of 0.98 and 0.02 is 0, not 0.5
  EXPECT_NEAR(std::fmod(d.mean()[1] + 0.5, 1.0) - 0.5, 0.0, 1e-12);
  EXPECT_NEAR(d.sd()[1], 0.02, 1e-12);
  // smoothing 0.5: halfway from the uniform start (0.5, 1/sqrt(12)); the floor holds
  Distribution h({false});
  h.refit({{1.0}, {1.0}}, 0.5, 0.2);
  EXPECT_DOUBLE_EQ(h.mean()[0], 0.75);
  EXPECT_DOUBLE_EQ(h.sd()[0], 0.5 / std::sqrt(12.0) > 0.2 ? 0.5 / std::sqrt(12.0) : 0.2);
  // samples stay in the cube: clipped, or wrapped when periodic
  sweep::SplitMix64 rng(1);
  for (int i = 0; i < 1000; ++i) {
    const UnitPoint u = d.sample(rng);
    EXPECT_GE(u[0], 0.0);
    EXPECT_LE(u[0], 1.0);
    EXPECT_GE(u[1], 0.0);
    EXPECT_LT(u[1], 1.0);
  }
}

}  // namespace
}  // namespace hribench::search
