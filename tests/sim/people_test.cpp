// The people's models on hand-made worlds: one social-force interaction worked by hand,
// ORCA's head-on swap and free walk, and solid bodies (walls and the robot stop people and
// the robot at the contact, within 1 cm).
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/sim/people.h"
#include "hribench/sim/world.h"

namespace hribench::sim {
namespace {

HumanSpec person(HumanModelKind model, Vec2 start, std::vector<Vec2> goals,
                 double speed_mps = 0.0) {
  HumanSpec h;
  h.start = start;
  h.model = model;
  if (model == HumanModelKind::kOrca) h.desired_speed_mps = 1.0;
  h.robot_as = RobotAs::kIgnored;
  for (const Vec2& g : goals) {
    Leg leg;
    leg.target = g;
    leg.speed_mps = speed_mps;
    h.path.push_back(leg);
  }
  return h;
}

// A model with the robot parked far away (it never moves: no drive commands).
WorldModel far_robot() {
  WorldModel m;
  m.robot_start = {0.0, -50.0};
  return m;
}

TEST(SocialForce, OneInteractionMatchesTheHandWorkedValue) {
  // i at (0, 0) walking +x at 1 m/s; j standing at (2, 1).
  //   d = (2, 1), |d| = 2.23607, e = (0.89443, 0.44721)
  //   D = 2 (1, 0) + e = (2.89443, 0.44721), |D| = 2.92877, t = (0.98827, 0.15270)
  //   theta = angle from t to e = atan2(t x e, t . e) = atan2(0.30539, 0.95223) = 0.31035
  //   B = 0.35 |D| = 1.02507; |d|/B = 2.18138
  //   slow = exp(-2.18138 - (3 B theta)^2) = exp(-2.18138 - 0.91046) = 0.045400
  //   turn = exp(-2.18138 - (2 B theta)^2) = exp(-2.18138 - 0.40465) = 0.075305
  //   f = -2.1 (slow t + turn t_left), t_left = (-0.15270, 0.98827)
  //     = -2.1 (0.044867 - 0.011499, 0.006932 + 0.074422) = (-0.07007, -0.17084)
  const Vec2 f = social_force_between({0.0, 0.0}, {1.0, 0.0}, {2.0, 1.0}, {0.0, 0.0});
  EXPECT_NEAR(f.x(), -0.07007, 1e-4);
  EXPECT_NEAR(f.y(), -0.17084, 1e-4);
}

TEST(SocialForce, OneWholeStepOfTwoAgentsMatchesTheHandWorkedValue) {
  // i at (0, 0), at rest, goal (10, 0) at 1.2 m/s; j at (2, 1), at rest, no goal. The first
  // decision (t = 0, period dt = 0.05 s), by hand:
  //   goal on i: alpha (v_des e_goal - v) / tau = 2 (1.2, 0) / 0.5 = (4.8, 0); on j: 0
  //   interaction, both at rest: D = e, t = e, theta = 0 (no sideways term), B = 0.35,
  //     |d| = 2.23607, exp(-|d| / B) = exp(-6.38877) = 0.0016803
  //     on i: -2.1 * 0.0016803 * (0.89443, 0.44721) = (-0.0031562, -0.0015781); on j: minus
  //   semi-implicit Euler: v_i = 0 + 0.05 (4.8 - 0.0031562, -0.0015781)
  //                            = (0.2398422, -0.0000789); v_j = (0.0001578, 0.0000789)
  //   both under the 1.2 m/s clamp; after the 1 ms step p_i = v_i * 0.001
  WorldModel m = far_robot();
  m.humans.emplace_back(person(HumanModelKind::kSocialForce, {0.0, 0.0}, {{10.0, 0.0}}));
  m.humans.emplace_back(person(HumanModelKind::kSocialForce, {2.0, 1.0}, {}));
  WorldState s = make_state(m, 1);
  step(m, s, 1000);
  EXPECT_NEAR(s.people[0].command_mps.x(), 0.2398422, 1e-7);
  EXPECT_NEAR(s.people[0].command_mps.y(), -0.0000789, 1e-7);
  EXPECT_NEAR(s.people[1].command_mps.x(), 0.0001578, 1e-7);
  EXPECT_NEAR(s.people[1].command_mps.y(), 0.0000789, 1e-7);
  EXPECT_NEAR(s.humans[0].x(), 0.2398422e-3, 1e-10);
  EXPECT_NEAR(s.humans[1].y(), 1.0 + 0.0000789e-3, 1e-10);
}

TEST(SocialForce, HeadOnAtTheSameSpeedRepelsAlongTheLine) {
  // d = (2, 0), v_i - v_j = (1, 0): D = (3, 0), t = e, theta = 0, B = 1.05:
  // f = -2.1 exp(-2 / 1.05) (1, 0) = (-0.31260, 0)
  const Vec2 f = social_force_between({0.0, 0.0}, {0.5, 0.0}, {2.0, 0.0}, {-0.5, 0.0});
  EXPECT_NEAR(f.x(), -2.1 * std::exp(-2.0 / 1.05), 1e-12);
  EXPECT_EQ(f.y(), 0.0);
}

TEST(Orca, TwoAgentsSwapHeadOnWithoutContact) {
  WorldModel m = far_robot();
  m.humans.emplace_back(person(HumanModelKind::kOrca, {-3.0, 0.0}, {{3.0, 0.0}}));
  m.humans.emplace_back(person(HumanModelKind::kOrca, {3.0, 0.0}, {{-3.0, 0.0}}));
  WorldState s = make_state(m, 1);
  double closest = 1e9;
  for (int i = 0; i < 15000; ++i) {
    step(m, s, 1000);
    closest = std::min(closest, (s.humans[0] - s.humans[1]).norm());
  }
  EXPECT_GT(closest, 0.4);  // two 0.2 m bodies never touched
  EXPECT_LT((s.humans[0] - Vec2(3.0, 0.0)).norm(), 0.1);
  EXPECT_LT((s.humans[1] - Vec2(-3.0, 0.0)).norm(), 0.1);
}

TEST(Orca, AFreeAgentWalksToItsGoalAtItsPreferredSpeed) {
  WorldModel m = far_robot();
  m.humans.emplace_back(person(HumanModelKind::kOrca, {0.0, 0.0}, {{6.0, 0.0}}));
  WorldState s = make_state(m, 1);
  advance(m, s, 3'000'000);
  // after the first decision it walks at 1 m/s: 3 m in 3 s less one 50 ms period at most
  EXPECT_NEAR(s.humans[0].x(), 3.0, 0.06);
  EXPECT_NEAR(s.people[0].velocity_mps.norm(), 1.0, 1e-9);
  advance(m, s, 7'000'000);
  EXPECT_LT((s.humans[0] - Vec2(6.0, 0.0)).norm(), 0.05);
}

TEST(SolidBodies, AScriptedWalkerStopsAtAWallWithinOneCentimetre) {
  WorldModel m = far_robot();
  m.obstacles.push_back({{1.0, -1.0}, {1.2, 1.0}});
  m.humans.emplace_back(person(HumanModelKind::kScripted, {0.0, 0.0}, {{3.0, 0.0}}, 1.2));
  WorldState s = make_state(m, 1);
  advance(m, s, 3'000'000);
  const double gap = distance_to_box(m.obstacles[0], s.humans[0]) - 0.2;
  EXPECT_LE(gap, 0.0);    // in contact ...
  EXPECT_GT(gap, -0.01);  // ... less than 1 cm deep
}

TEST(SolidBodies, ReactiveWalkersBlockedByAWallStayOutOfIt) {
  for (HumanModelKind kind : {HumanModelKind::kSocialForce, HumanModelKind::kOrca}) {
    WorldModel m = far_robot();
    m.obstacles.push_back({{1.0, -3.0}, {1.2, 3.0}});
    m.humans.emplace_back(person(kind, {0.0, 0.0}, {{3.0, 0.0}}));
    WorldState s = make_state(m, 1);
    double deepest = 0.0;
    for (int i = 0; i < 5000; ++i) {
      step(m, s, 1000);
      deepest = std::min(deepest, distance_to_box(m.obstacles[0], s.humans[0]) - 0.2);
    }
    EXPECT_GT(deepest, -0.01) << static_cast<int>(kind);
    EXPECT_LT(s.humans[0].x(), 1.0) << static_cast<int>(kind);
  }
}

TEST(SolidBodies, AScriptedWalkerThroughTheRobotWaitsAtTheContact) {
  WorldModel m;
  m.humans.emplace_back(person(HumanModelKind::kScripted, {2.0, 0.0}, {{-2.0, 0.0}}, 1.2));
  WorldState s = make_state(m, 1);
  advance(m, s, 5'000'000);
  const double clearance = clearance_m(m, s);
  EXPECT_LE(clearance, 0.0);
  EXPECT_GT(clearance, -0.01);
  EXPECT_GT(s.humans[0].x(), 0.0);  // still on its own side
}

TEST(SolidBodies, ARobotDrivingIntoAPersonStopsAtTheContact) {
  WorldModel m;
  m.humans.emplace_back(person(HumanModelKind::kScripted, {0.8, 0.0}, {}));
  WorldState s = make_state(m, 1);
  s.drive = {0, 0, 0};
  // drive straight at the person (+x in the world) until well past where it stands
  for (int i = 0; i < 10000; ++i) {
    const Vec2 next = s.position + Vec2(0.0002, 0.0);
    if (!robot_presses_person(m, s, next)) s.position = next;
  }
  const double clearance = clearance_m(m, s);
  EXPECT_LE(clearance, 0.0);
  EXPECT_GT(clearance, -0.01);
}

TEST(DrawnParameters, AFixedNumberDrawsNothingFromTheStream) {
  WorldModel m = far_robot();
  m.humans.emplace_back(person(HumanModelKind::kSocialForce, {0.0, 0.0}, {{3.0, 0.0}}));
  WorldState s = make_state(m, 7);
  std::mt19937_64 fresh(7);
  EXPECT_EQ(s.rng(), fresh());  // the run's stream is where it was
  EXPECT_EQ(s.people[0].desired_speed_mps, 1.2);
  EXPECT_EQ(s.people[0].behavior_duration_s, 40.0);
}

TEST(DrawnParameters, AUniformSpeedIsTheStreamsFirstNumberScaledIntoItsRange) {
  HumanSpec h = person(HumanModelKind::kSocialForce, {0.0, 0.0}, {{3.0, 0.0}});
  h.desired_speed_spread = {Spread::Kind::kUniform, 0.0, 0.0, 0.8, 1.4};
  WorldModel m = far_robot();
  m.humans.emplace_back(h);
  const WorldState s = make_state(m, 7);
  // by hand: the first 53 bits of mt19937_64(7) as a fraction of [0, 1), into [0.8, 1.4)
  std::mt19937_64 fresh(7);
  const double u = static_cast<double>(fresh() >> 11) * 0x1.0p-53;
  EXPECT_DOUBLE_EQ(s.people[0].desired_speed_mps, 0.8 + 0.6 * u);
}

TEST(DrawnParameters, NormalDrawsAreClampedAndCentredOnTheMean) {
  HumanSpec h = person(HumanModelKind::kSocialForce, {0.0, 0.0}, {{3.0, 0.0}});
  h.behavior = Behavior::kCurious;
  h.desired_speed_spread = {Spread::Kind::kNormal, 1.2, 0.2, 0.9, 1.6};
  h.behavior_duration_spread = {Spread::Kind::kUniform, 0.0, 0.0, 10.0, 20.0};
  WorldModel m = far_robot();
  m.humans.emplace_back(h);
  double sum = 0.0, lowest = 9.0, highest = 0.0;
  const int n = 4000;
  for (int seed = 1; seed <= n; ++seed) {
    const WorldState s = make_state(m, static_cast<uint64_t>(seed));
    const double v = s.people[0].desired_speed_mps;
    sum += v;
    lowest = std::min(lowest, v);
    highest = std::max(highest, v);
    EXPECT_GE(s.people[0].behavior_duration_s, 10.0);
    EXPECT_LT(s.people[0].behavior_duration_s, 20.0);
    EXPECT_EQ(s.people[0].behavior_dist_m, 1.5);  // not drawn: curious's default
  }
  // 1.5 sd below the mean (6.7% of draws) and 2 sd above (2.3%) both happen in 4000
  // draws: they sit exactly on min and max, never beyond
  EXPECT_EQ(lowest, 0.9);
  EXPECT_EQ(highest, 1.6);
  // the clamp at 0.9 lifts the mean a little: E = 1.2 + 0.2 (phi(1.5) - 1.5 Phi(-1.5)) ...
  // near 1.2 either way; 4000 draws give a standard error of 0.003
  EXPECT_NEAR(sum / n, 1.2, 0.02);
}

TEST(DrawnParameters, TheSameSeedDrawsTheSamePeopleInAFixedOrder) {
  HumanSpec a = person(HumanModelKind::kSocialForce, {0.0, 0.0}, {{3.0, 0.0}});
  a.desired_speed_spread = {Spread::Kind::kUniform, 0.0, 0.0, 0.8, 1.4};
  WorldModel one = far_robot();
  one.humans.emplace_back(a);
  WorldModel two = one;
  HumanSpec b = a;
  b.start = {0.0, 2.0};
  b.desired_speed_spread = {Spread::Kind::kNormal, 1.0, 0.1, 0.5, 1.5};
  two.humans.emplace_back(b);
  const WorldState s1 = make_state(one, 3), s2 = make_state(two, 3), s3 = make_state(two, 3);
  // person 1 draws first, so a second person's draws leave its value alone
  EXPECT_EQ(s1.people[0].desired_speed_mps, s2.people[0].desired_speed_mps);
  EXPECT_EQ(s2.people[1].desired_speed_mps, s3.people[1].desired_speed_mps);
  EXPECT_NE(s2.people[1].desired_speed_mps, make_state(two, 4).people[1].desired_speed_mps);
}

TEST(DrawnParameters, AFreeWalkerWalksAtItsDrawnSpeed) {
  HumanSpec h = person(HumanModelKind::kOrca, {0.0, 0.0}, {{20.0, 0.0}});
  h.desired_speed_spread = {Spread::Kind::kUniform, 0.0, 0.0, 0.5, 1.5};
  WorldModel m = far_robot();
  m.humans.emplace_back(h);
  WorldState s = make_state(m, 11);
  advance(m, s, 2'000'000);
  EXPECT_NEAR(s.people[0].velocity_mps.norm(), s.people[0].desired_speed_mps, 1e-9);
}

}  // namespace
}  // namespace hribench::sim
