// The social-navigation metrics and the contact attribution of core::Metrics, fed by hand:
// the robot and one person placed step by step, against times and speeds worked out on
// paper.
//
// The world: the robot's rim 0.25 m, one person of radius 0.2 m on the x axis, so a person
// whose centre is D from the robot's has clearance (edge to edge) D - 0.45 m. Every step
// lasts 100 ms and is charged to the state it ends in.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/core/metrics.h"

namespace hribench::core {
namespace {

constexpr int64_t kStepUs = 100'000;
constexpr double kEps = 1e-9;

// Drives a Metrics through hand-made states, the person starting at person_x_m.
class Feed {
 public:
  explicit Feed(double person_x_m, double robot_x_m = 0.0)
      : model_(make_model(person_x_m, robot_x_m)),
        state_(sim::make_state(model_, 1)),
        m_(model_, 0.5) {}

  // One step that ends at step k (t = k / 10 s) with the robot and the person at these x.
  void step(int k, double robot_x_m, double person_x_m) {
    state_.t_us = k * kStepUs;
    state_.position = {robot_x_m, 0.0};
    state_.humans[0] = {person_x_m, 0.0};
    m_.on_step(state_, kStepUs);
  }
  Summary finish() { return m_.finish(state_); }

 private:
  static sim::WorldModel make_model(double person_x_m, double robot_x_m) {
    sim::WorldModel model;
    model.robot_start = {robot_x_m, 0.0};
    sim::HumanSpec h;
    h.start = {person_x_m, 0.0};
    model.humans.emplace_back(h);
    return model;
  }

  sim::WorldModel model_;
  sim::WorldState state_;
  Metrics m_;
};

TEST(SocialMetrics, APersonWalkingAtAStandingRobotSpendsKnownSharesInEachZone) {
  // clearance 3.975 m at the start, closing at 0.5 m/s (0.05 m a step) for 76 steps to
  // 0.175 m, then standing until step 100 (10 s): after step k the clearance is
  // 3.975 - 0.05 k, and no boundary falls on a step's end
  //   public   >= 3.6  : k = 1..7    0.7 s
  //   social  [1.2,3.6): k = 8..55   4.8 s  -> 48 %
  //   personal[.45,1.2): k = 56..70  1.5 s  -> 15 %
  //   intimate < 0.45  : k = 71..100 3.0 s  -> 30 %
  //   danger   < 0.2   : k = 76..100 2.5 s  -> 0.25 of the run
  const double start_x = 0.45 + 3.975;
  Feed f(start_x);
  for (int k = 1; k <= 100; ++k) f.step(k, 0.0, start_x - 0.05 * std::min(k, 76));
  const Summary s = f.finish();
  EXPECT_NEAR(s.social_space_time_pct, 48.0, kEps);
  EXPECT_NEAR(s.personal_space_time_pct, 15.0, kEps);
  EXPECT_NEAR(s.intimate_space_time_pct, 30.0, kEps);
  EXPECT_NEAR(s.danger_frequency, 0.25, kEps);
  // the least clearance / closing speed is at the last walking step: 0.175 / 0.5
  ASSERT_TRUE(s.min_time_to_collision_s);
  EXPECT_NEAR(*s.min_time_to_collision_s, 0.35, kEps);
  // 76 steps of 0.05 m in 10 s; the robot never moved
  ASSERT_EQ(s.avg_speed_mps.size(), 1u);
  EXPECT_NEAR(s.avg_speed_mps[0], 0.38, kEps);
  EXPECT_EQ(s.path_length_m, 0.0);
  EXPECT_NEAR(s.time_not_moving_s, 10.0, kEps);
  EXPECT_EQ(s.contacts, 0);
}

TEST(SocialMetrics, NobodyClosingInGivesANullTimeToCollision) {
  // a person walking away at 0.5 m/s from clearance 1.0 m
  Feed f(1.45);
  for (int k = 1; k <= 10; ++k) f.step(k, 0.0, 1.45 + 0.05 * k);
  const Summary s = f.finish();
  EXPECT_FALSE(s.min_time_to_collision_s);
  EXPECT_NEAR(s.avg_speed_mps[0], 0.5, kEps);
}

TEST(SocialMetrics, PathLengthAddsUpTheDriveNotTheDisplacement) {
  // 1 m out along x in 10 steps (1 m/s), 0.5 m back in 5: 1.5 m of path, 0.5 m away;
  // then 5 steps standing: 0.5 s not moving
  Feed f(10.0);
  int k = 0;
  for (int i = 1; i <= 10; ++i) f.step(++k, 0.1 * i, 10.0);
  for (int i = 1; i <= 5; ++i) f.step(++k, 1.0 - 0.1 * i, 10.0);
  for (int i = 1; i <= 5; ++i) f.step(++k, 0.5, 10.0);
  const Summary s = f.finish();
  EXPECT_NEAR(s.path_length_m, 1.5, kEps);
  EXPECT_NEAR(s.time_not_moving_s, 0.5, kEps);
}

struct Attribution {
  int contacts, robot_on_person, person_on_robot;
};

// The person at centre distance 0.55 m (clearance 0.1 m); each mover closes `robot_mps`
// or `person_mps` for 10 steps, then both stand.
Attribution contact_of(double robot_mps, double person_mps) {
  Feed f(0.55);
  for (int k = 1; k <= 10; ++k) f.step(k, robot_mps * 0.1 * k, 0.55 - person_mps * 0.1 * k);
  for (int k = 11; k <= 15; ++k) f.step(k, robot_mps * 1.0, 0.55 - person_mps * 1.0);
  const Summary s = f.finish();
  return {s.contacts, s.robot_on_person_contacts, s.person_on_robot_contacts};
}

TEST(SocialMetrics, ARobotDrivingIntoAStandingPersonIsARobotOnPersonContact) {
  // 0.15 m/s: the clearance reaches -0.005 m at step 7
  const Attribution a = contact_of(0.15, 0.0);
  EXPECT_EQ(a.contacts, 1);
  EXPECT_EQ(a.robot_on_person, 1);
  EXPECT_EQ(a.person_on_robot, 0);
}

TEST(SocialMetrics, APersonWalkingIntoAStandingRobotIsAPersonOnRobotContact) {
  const Attribution a = contact_of(0.0, 0.15);
  EXPECT_EQ(a.contacts, 1);
  EXPECT_EQ(a.robot_on_person, 0);
  EXPECT_EQ(a.person_on_robot, 1);
}

TEST(SocialMetrics, AContactBothMovedIntoCountsForBoth) {
  const Attribution a = contact_of(0.12, 0.12);
  EXPECT_EQ(a.contacts, 1);
  EXPECT_EQ(a.robot_on_person, 1);
  EXPECT_EQ(a.person_on_robot, 1);
}

TEST(SocialMetrics, ACreepBelowTheAttributionSpeedCountsForNeither) {
  // 0.04 m/s each is under the 0.05 m/s that attributes a contact: 0.08 m/s together
  // still closes the 0.1 m (at step 13)
  Feed f(0.55);
  for (int k = 1; k <= 20; ++k) f.step(k, 0.004 * k, 0.55 - 0.004 * k);
  const Summary s = f.finish();
  EXPECT_EQ(s.contacts, 1);
  EXPECT_EQ(s.robot_on_person_contacts, 0);
  EXPECT_EQ(s.person_on_robot_contacts, 0);
}

}  // namespace
}  // namespace hribench::core
