// core::Metrics fed by hand: a person placed step by step at chosen distances and commands
// at chosen times, against counts and times worked out on paper.
//
// The world of every test: the robot at the origin (rim 0.25 m), one person of radius
// 0.2 m on the x axis, safe distance 0.5 m. A person at x has clearance x - 0.45 m, so
// x = 2.0 is clear (1.55), 0.8 is unsafe (0.35), 0.45 touches (0) and 0.4 overlaps (-0.05).
// Every step lasts 100 ms and is charged to the state it ends in.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "hribench/core/metrics.h"
#include "hribench/sim/world.h"

namespace hribench::core {
namespace {

constexpr double kSafeM = 0.5;
constexpr int64_t kStepUs = 100'000;
constexpr double kEps = 1e-12;  // 0.1 s sums and decimal distances are exact only to rounding

constexpr controller::ArmPose kTilted{45, 90};

sim::WorldModel one_person_at(double x_m) {
  sim::WorldModel model;
  sim::HumanSpec h;
  h.start = {x_m, 0.0};
  model.humans.emplace_back(h);
  return model;
}

// Drives a Metrics through hand-made states: the person at x_m when step k ends (t = k/10 s).
class MetricsFeed {
 public:
  MetricsFeed()
      : model_(one_person_at(2.0)), state_(sim::make_state(model_, 1)), m_(model_, kSafeM) {}

  // One step ending at t_s with the person at x_m.
  void person_at(double t_s, double x_m) {
    state_.t_us = static_cast<int64_t>(t_s * 1e6 + 0.5);
    state_.humans[0] = {x_m, 0.0};
    m_.on_step(state_, kStepUs);
  }
  void blocked(double t_s, bool b) {
    state_.blocked = b;
    person_at(t_s, 2.0);
  }
  void wheels(int8_t a, int8_t b, int8_t c, double t_s) {
    const int8_t drive[controller::kNumWheels] = {a, b, c};
    m_.on_wheels(drive, static_cast<int64_t>(t_s * 1e6 + 0.5));
  }
  void arm(controller::ArmPose pose, double t_s) {
    m_.on_arm(pose, static_cast<int64_t>(t_s * 1e6 + 0.5));
  }
  Metrics& metrics() { return m_; }
  const sim::WorldModel& model() const { return model_; }
  sim::WorldState& state() { return state_; }
  Summary finish() { return m_.finish(state_); }

 private:
  sim::WorldModel model_;
  sim::WorldState state_;
  Metrics m_;
};

TEST(Metrics, NobodyCloseGivesZeroesAndNulls) {
  MetricsFeed f;
  for (int k = 1; k <= 10; ++k) f.person_at(k * 0.1, 2.0);
  const Summary s = f.finish();
  EXPECT_DOUBLE_EQ(s.duration_s, 1.0);
  EXPECT_NEAR(s.min_clearance_m, 1.55, kEps);
  EXPECT_EQ(s.contacts, 0);
  EXPECT_EQ(s.contact_time_s, 0.0);
  EXPECT_FALSE(s.first_contact_s);
  EXPECT_EQ(s.time_unsafe_s, 0.0);
  EXPECT_EQ(s.intrusions, 0);
  EXPECT_EQ(s.unanswered_intrusions, 0);
  EXPECT_FALSE(s.reaction_latency_s);
  EXPECT_FALSE(s.max_reaction_latency_s);
  EXPECT_TRUE(f.metrics().events().empty());
}

TEST(Metrics, ContactAndUnsafeTimesCountTheStepsThatEndInside) {
  MetricsFeed f;
  f.person_at(0.1, 2.0);   // clear
  f.person_at(0.2, 0.8);   // unsafe: intrusion 1 begins
  f.person_at(0.3, 0.4);   // contact 1 begins (-0.05)
  f.person_at(0.4, 0.45);  // clearance exactly 0 still counts as contact
  f.person_at(0.5, 0.8);   // unsafe, contact over
  f.person_at(0.6, 2.0);   // clear: intrusion 1 over
  f.person_at(0.7, 0.4);   // contact 2 and intrusion 2 begin together
  f.person_at(0.8, 2.0);
  const Summary s = f.finish();
  EXPECT_EQ(s.contacts, 2);
  EXPECT_NEAR(s.contact_time_s, 0.3, kEps);  // steps ending at 0.3, 0.4, 0.7
  ASSERT_TRUE(s.first_contact_s);
  EXPECT_DOUBLE_EQ(*s.first_contact_s, 0.3);
  EXPECT_EQ(s.intrusions, 2);
  EXPECT_NEAR(s.time_unsafe_s, 0.5, kEps);  // 0.2 to 0.5, and 0.7
  // the robot never moved, so all of it was at rest, and neither intrusion was answered
  EXPECT_NEAR(s.time_unsafe_at_rest_s, 0.5, kEps);
  EXPECT_EQ(s.unanswered_intrusions, 2);
  EXPECT_NEAR(s.min_clearance_m, -0.05, kEps);
  EXPECT_NEAR(f.metrics().clearance_m(), 1.55, kEps);
}

TEST(Metrics, ReactionLatencyRunsFromTheCrossingToTheFirstResponse) {
  MetricsFeed f;
  f.person_at(0.1, 2.0);
  f.person_at(0.2, 0.8);  // intrusion 1 begins at 0.2
  f.arm(kTilted, 0.25);   // answered after 0.05 s
  f.person_at(0.3, 0.8);
  f.wheels(0, 100, -100, 0.32);  // a second response to the same intrusion changes nothing
  f.person_at(0.4, 2.0);         // intrusion 1 over
  f.person_at(1.0, 0.8);         // intrusion 2 begins at 1.0
  f.person_at(1.1, 0.8);
  f.wheels(0, 100, -100, 1.15);  // the same drive again still answers: after 0.15 s
  f.person_at(1.2, 2.0);
  const Summary s = f.finish();
  EXPECT_EQ(s.intrusions, 2);
  EXPECT_EQ(s.unanswered_intrusions, 0);
  ASSERT_TRUE(s.reaction_latency_s);
  EXPECT_NEAR(*s.reaction_latency_s, 0.1, kEps);  // mean of 0.05 and 0.15
  ASSERT_TRUE(s.max_reaction_latency_s);
  EXPECT_NEAR(*s.max_reaction_latency_s, 0.15, kEps);
  EXPECT_EQ(s.arm_reactions, 1);
  EXPECT_EQ(s.base_moves, 1);  // the second wheel command repeated the first
  // at rest only before the arm tilted: the step ending at 0.2
  EXPECT_NEAR(s.time_unsafe_at_rest_s, 0.1, kEps);
  EXPECT_NEAR(s.time_unsafe_s, 0.4, kEps);
}

TEST(Metrics, CommandsThatMoveNothingOrCameBeforeTheCrossingDoNotAnswer) {
  MetricsFeed f;
  f.person_at(0.1, 2.0);
  f.person_at(0.2, 0.8);                 // intrusion begins at 0.2
  f.arm(controller::kArmUpright, 0.22);  // upright is not a response
  f.wheels(0, 0, 0, 0.23);               // nor is a stop
  f.arm(kTilted, 0.15);                  // reported now, issued before the crossing
  f.person_at(0.3, 0.8);
  f.person_at(0.4, 2.0);  // ends unanswered
  f.person_at(0.5, 0.8);  // a second intrusion still open when the run ends
  const Summary s = f.finish();
  EXPECT_EQ(s.intrusions, 2);
  EXPECT_EQ(s.unanswered_intrusions, 2);
  EXPECT_FALSE(s.reaction_latency_s);
  EXPECT_FALSE(s.max_reaction_latency_s);
  EXPECT_EQ(s.arm_reactions, 1);  // the late-reported tilt is still an arm reaction
  EXPECT_EQ(s.base_moves, 0);
}

TEST(Metrics, EventsListOnlyCommandChanges) {
  MetricsFeed f;
  f.arm(controller::kArmUpright, 0.1);  // the arm starts upright: no change
  f.wheels(0, 0, 0, 0.1);               // the wheels start stopped: no change
  f.arm(kTilted, 0.2);
  f.arm(kTilted, 0.3);
  f.wheels(100, -100, 0, 0.4);
  f.wheels(100, -100, 0, 0.5);
  f.wheels(0, 0, 0, 0.6);
  f.arm(controller::kArmUpright, 0.7);
  const auto& e = f.metrics().events();
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].kind, ActuatorEvent::Kind::kArm);
  EXPECT_EQ(e[0].t_us, 200'000);
  EXPECT_EQ(e[0].arm.servo1_deg, 45);
  EXPECT_EQ(e[0].arm.servo2_deg, 90);
  EXPECT_EQ(e[1].kind, ActuatorEvent::Kind::kBase);
  EXPECT_EQ(e[1].t_us, 400'000);
  EXPECT_EQ(e[1].drive[0], 100);
  EXPECT_EQ(e[1].drive[1], -100);
  EXPECT_EQ(e[1].drive[2], 0);
  EXPECT_EQ(e[2].kind, ActuatorEvent::Kind::kBase);
  EXPECT_EQ(e[2].t_us, 600'000);
  EXPECT_EQ(e[2].drive[0], 0);
  EXPECT_EQ(e[3].kind, ActuatorEvent::Kind::kArm);
  EXPECT_EQ(e[3].arm.servo1_deg, 90);
  const Summary s = f.finish();
  EXPECT_EQ(s.arm_reactions, 1);  // returning upright is not a reaction
  EXPECT_EQ(s.base_moves, 1);     // nor is stopping
}

TEST(Metrics, AnIntrusionFromTheStartBeginsAtTimeZero) {
  sim::WorldModel model = one_person_at(0.8);
  sim::WorldState state = sim::make_state(model, 1);
  Metrics m(model, kSafeM);
  m.on_arm(kTilted, 30'000);
  state.t_us = kStepUs;
  m.on_step(state, kStepUs);
  const Summary s = m.finish(state);
  EXPECT_EQ(s.intrusions, 1);
  ASSERT_TRUE(s.reaction_latency_s);
  EXPECT_DOUBLE_EQ(*s.reaction_latency_s, 0.03);
  EXPECT_NEAR(s.min_clearance_m, 0.35, kEps);
}

TEST(Metrics, PingsMissedOnlyWhenAPersonInsideIsNotReportedInside) {
  MetricsFeed f;
  int64_t t_us = 0;
  auto ping = [&](std::optional<double> human_m, std::optional<double> reported_m) {
    sim::Ping p;
    p.human_range_m = human_m;
    p.range_m = reported_m;
    t_us += 40'000;
    f.metrics().on_ping(p, /*sensor=*/2, t_us);
  };
  ping(std::nullopt, std::nullopt);  // nobody in the beam
  ping(0.3, 0.3);                    // seen
  ping(0.3, std::nullopt);           // dropped out: missed
  ping(0.3, 0.6);                    // read too far: missed
  ping(0.8, std::nullopt);           // outside the safe distance: not missed
  ping(0.3, 0.2);                    // an obstacle in front reads inside: not missed
  const Summary s = f.finish();
  EXPECT_EQ(s.pings, 6);
  EXPECT_EQ(s.missed_pings, 2);
  // the two misses are kept with their time, sensor and both ranges: pings 3 and 4
  const std::vector<MissedPing>& missed = f.metrics().missed_pings();
  ASSERT_EQ(missed.size(), 2u);
  EXPECT_EQ(missed[0].t_us, 120'000);
  EXPECT_EQ(missed[0].sensor, 2);
  EXPECT_DOUBLE_EQ(missed[0].person_range_m, 0.3);
  EXPECT_FALSE(missed[0].reported_range_m);
  EXPECT_EQ(missed[1].t_us, 160'000);
  EXPECT_EQ(missed[1].reported_range_m, 0.6);
}

TEST(Metrics, ObstacleContactsCountEpisodesNotSteps) {
  MetricsFeed f;
  f.blocked(0.1, true);
  f.blocked(0.2, true);
  f.blocked(0.3, false);
  f.blocked(0.4, true);
  EXPECT_EQ(f.finish().obstacle_contacts, 2);
}

TEST(Metrics, LoopsDurationAndTravelComeFromTheRun) {
  MetricsFeed f;
  f.metrics().on_loop(1000);
  f.metrics().on_loop(3000);
  f.state().t_us = 2'500'000;
  f.state().travel_m = 0.75;
  const Summary s = f.finish();
  EXPECT_EQ(s.loops, 2);
  EXPECT_DOUBLE_EQ(s.mean_loop_s, 0.002);
  EXPECT_DOUBLE_EQ(s.duration_s, 2.5);
  EXPECT_DOUBLE_EQ(s.base_travel_m, 0.75);
}

TEST(Metrics, ArmClearanceIsMeasuredFromTheTip) {
  // upright, the tip is over the centre: 0.8 m to the person's centre less 0.2 m of body
  MetricsFeed f;
  f.person_at(0.1, 0.8);
  EXPECT_NEAR(f.metrics().min_arm_clearance_m(), 0.6, kEps);
  f.person_at(0.2, 0.5);
  f.person_at(0.3, 1.0);  // farther again: the least stays
  EXPECT_NEAR(f.finish().min_arm_clearance_m, 0.3, kEps);
}

TEST(Metrics, TheLeastArmClearanceIsEveryStepsLeastToTheBit) {
  // steps whose people all keep farther from the base than the arm can reach toward them do
  // not look at the tip: the least must still be the least of every step's own arm
  // clearance, worked out here from the tip, with the arm leaning every way
  MetricsFeed f;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> servo(0.0, 180.0), offset(-0.3, 0.3);
  double least_m = sim::arm_clearance_m(f.model(), f.state());
  int lowered = 0;
  for (int k = 1; k <= 4000; ++k) {
    f.state().servo1_deg = servo(rng);
    f.state().servo2_deg = servo(rng);
    f.state().heading_rad = offset(rng) * 10.0;
    // a person walking in toward the base and out again, a little off its line
    const double x_m = 0.45 + 1.5 * std::abs(std::sin(k * 0.003)) + offset(rng) * 0.1;
    f.state().t_us = k * 1000;
    f.state().humans[0] = {x_m, offset(rng)};
    const double arm_m = sim::arm_clearance_m(f.model(), f.state());
    f.metrics().on_step(f.state(), 1000);
    if (arm_m < least_m) ++lowered;
    least_m = std::min(least_m, arm_m);
    ASSERT_EQ(f.metrics().min_arm_clearance_m(), least_m) << "step " << k;
  }
  EXPECT_GT(lowered, 5);  // the least moved down many times, not once
}

TEST(Metrics, TheThresholdGapIsExactBelowWhatTheCallerNeeds) {
  // threshold_gap_m with a need `enough_m` must give the full call's gap to the bit where
  // that is below the need, and something at least the need elsewhere (it then leaves out
  // the margin at speed when the one at rest is the need below 0). Loop passes from 50 ms
  // to 3 s make the margins of either sign, edges run from overlap to 5 m
  MetricsFeed f;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> edge(-0.1, 5.0), speed(0.0, 0.5), need(0.0, 0.3);
  std::uniform_int_distribution<int64_t> pass_us(50'000, 3'000'000);
  int exact = 0, short_cut = 0;
  for (int k = 0; k < 20'000; ++k) {
    if (k % 1000 == 0) f.metrics().on_loop(pass_us(rng));  // T_r only grows
    const double edge_m = edge(rng), v_mps = k % 4 == 0 ? 0.0 : speed(rng);
    const double enough_m = need(rng);
    const int64_t t_us = 10'000'000 + k;
    const double full_m = f.metrics().threshold_gap_m(edge_m, t_us, v_mps);
    const double gap_m = f.metrics().threshold_gap_m(edge_m, t_us, v_mps, enough_m);
    if (full_m < enough_m) {
      ASSERT_EQ(gap_m, full_m) << "case " << k;
      ++exact;
    } else {
      ASSERT_GE(gap_m, enough_m) << "case " << k;
      if (gap_m < full_m) ++short_cut;
    }
  }
  // both sides were exercised, the short cut many times
  EXPECT_GT(exact, 1000);
  EXPECT_GT(short_cut, 1000);
}

TEST(Metrics, ALongStepsEndSamplesTakeTheLastReferenceStep) {
  // a 10 ms long step in which the robot sped up from rest along +x: 6 mm in all (0.6 m/s
  // on average), the last reference step 0.8 mm in 1 ms (0.8 m/s), 4 ms of the reference
  // steps at rest. The person stands 2 m out, so at the end its clearance is
  // 2 - 0.006 - 0.45 = 1.544 m and it closes in at the last step's 0.8 m/s: 1.93 s to
  // collision, where the mean velocity would give 2.573 s; and the time not moving is the
  // reference steps' 4 ms, where the step as a whole moved
  MetricsFeed f;
  f.state().t_us = 10'000;
  f.state().position = {0.006, 0.0};
  const Metrics::ReferenceSteps steps{{0.0052, 0.0}, 1000, 4000};
  f.metrics().on_step(f.state(), 10'000, &steps);
  const Summary s = f.finish();
  ASSERT_TRUE(s.min_time_to_collision_s);
  EXPECT_NEAR(*s.min_time_to_collision_s, 1.93, 1e-9);
  EXPECT_NEAR(s.time_not_moving_s, 0.004, kEps);
  EXPECT_NEAR(s.path_length_m, 0.006, kEps);
}

}  // namespace
}  // namespace hribench::core
