// sim::step and its neighbours on hand-made models: people on scripted legs, wheels at full
// drive, contact with walls and people, and one random stream per seed.
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/controller/platform.h"
#include "hribench/sim/world.h"

namespace hribench::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

HumanSpec walker(Vec2 start, std::vector<Leg> path) {
  HumanSpec h;
  h.start = start;
  h.path = std::move(path);
  return h;
}

Leg go(Vec2 target, double speed_mps) {
  Leg leg;
  leg.target = target;
  leg.speed_mps = speed_mps;
  return leg;
}

Leg wait(double wait_s) {
  Leg leg;
  leg.is_wait = true;
  leg.wait_s = wait_s;
  return leg;
}

void set_drive(WorldState& s, controller::Primitive p) {
  int8_t d[controller::kNumWheels];
  controller::primitive_drive(p, d);
  for (int i = 0; i < controller::kNumWheels; ++i) s.drive[i] = d[i];
}

TEST(World, APersonOnALegMovesSpeedTimesDtEachStep) {
  WorldModel model;
  model.humans.emplace_back(walker({1.0, 0.0}, {go({3.0, 0.0}, 0.5)}));
  WorldState s = make_state(model, 1);
  EXPECT_EQ(s.humans[0], Vec2(1.0, 0.0));
  step(model, s, 100'000);  // 0.1 s at 0.5 m/s: 5 cm
  EXPECT_NEAR(s.humans[0].x(), 1.05, 1e-12);
  EXPECT_EQ(s.humans[0].y(), 0.0);
  EXPECT_EQ(s.t_us, 100'000);
  advance(model, s, 1'900'000);  // 2 s in all: 1 m
  EXPECT_NEAR(s.humans[0].x(), 2.0, 1e-12);
  advance(model, s, 3'000'000);  // the 2 m leg took 4 s; then the person stands at its end
  EXPECT_EQ(s.humans[0], Vec2(3.0, 0.0));
}

TEST(World, APersonWaitsThenWalksThenStands) {
  WorldModel model;
  model.humans.emplace_back(walker({0.0, 2.0}, {wait(1.0), go({0.0, 1.0}, 0.25)}));
  WorldState s = make_state(model, 1);
  advance(model, s, 1'000'000);
  EXPECT_EQ(s.humans[0], Vec2(0.0, 2.0));  // still waiting at 1 s
  advance(model, s, 2'000'000);            // 2 s of walking at 0.25 m/s: 0.5 m
  EXPECT_NEAR(s.humans[0].y(), 1.5, 1e-12);
  advance(model, s, 10'000'000);
  EXPECT_EQ(s.humans[0], Vec2(0.0, 1.0));
}

TEST(World, WheelsWithoutLagReachFullSpeedInOneStep) {
  WorldModel model;
  model.platform.spin_up_tau_s = 0.0;
  WorldState s = make_state(model, 1);
  set_drive(s, controller::Primitive::kMinusM);  // {100, -100, 0}: heading 90 deg, +y
  step(model, s, 1000);
  const double full_mps = wheel_speed_for_top_speed(model.platform.top_speed_mps);
  EXPECT_DOUBLE_EQ(s.wheel_mps[0], full_mps);
  EXPECT_DOUBLE_EQ(s.wheel_mps[1], -full_mps);
  EXPECT_EQ(s.wheel_mps[2], 0.0);
  advance(model, s, 999'000);  // 1 s at the top speed along +y
  EXPECT_NEAR(s.position.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.position.y(), model.platform.top_speed_mps, 1e-12);
  EXPECT_NEAR(s.travel_m, model.platform.top_speed_mps, 1e-12);
}

TEST(World, WheelsFromRestFollowTheFirstOrderLag) {
  WorldModel model;  // spin-up lag 79 ms
  WorldState s = make_state(model, 1);
  set_drive(s, controller::Primitive::kMinusM);
  const double full_mps = wheel_speed_for_top_speed(model.platform.top_speed_mps);
  advance(model, s, 79'000);  // one time constant: 1 - 1/e of the way
  EXPECT_NEAR(s.wheel_mps[0], full_mps * (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(s.wheel_mps[1], -full_mps * (1.0 - std::exp(-1.0)), 1e-12);
  advance(model, s, 1'921'000);  // two seconds: 25 time constants, at full speed
  EXPECT_NEAR(s.wheel_mps[0], full_mps, 1e-9);
  // half drive aims at (50 - 20) / (100 - 20) of full speed past the 20 % deadband; the
  // brake (no spin-down lag) gets there in one step
  s.drive = {50, -50, 0};
  step(model, s, 1000);
  EXPECT_DOUBLE_EQ(s.wheel_mps[0], 0.375 * full_mps);
  EXPECT_DOUBLE_EQ(s.wheel_mps[1], -0.375 * full_mps);
  s.drive = {0, 0, 0};
  step(model, s, 1000);
  EXPECT_EQ(s.wheel_mps[0], 0.0);
  EXPECT_EQ(s.wheel_mps[1], 0.0);
}

TEST(World, TouchingAWallMeansTheRimWithinIt) {
  WorldModel model;
  model.obstacles.push_back({{1.0, -2.0}, {1.1, 2.0}});  // a wall whose face is x = 1
  EXPECT_FALSE(touches_obstacle(model, {0.74, 0.0}));    // 1 cm of air
  EXPECT_FALSE(touches_obstacle(model, {0.75, 0.0}));    // the rim just reaches the face
  EXPECT_TRUE(touches_obstacle(model, {0.76, 0.0}));
  EXPECT_TRUE(touches_obstacle(model, {1.05, 0.0}));  // inside
  EXPECT_FALSE(touches_obstacle(model, {0.0, 0.0}));
}

TEST(World, AStepIntoAWallIsRefusedAndOneAwayIsTaken) {
  WorldModel model;
  model.platform.spin_up_tau_s = 0.0;
  model.obstacles.push_back({{-2.0, 0.5}, {2.0, 0.6}});  // face at y = 0.5
  model.robot_start = {0.0, 0.2499};                     // 0.1 mm from touching
  WorldState s = make_state(model, 1);
  set_drive(s, controller::Primitive::kMinusM);  // +y: a 1 ms step covers 0.2 mm
  step(model, s, 1000);
  EXPECT_TRUE(s.blocked);
  EXPECT_EQ(s.position, Vec2(0.0, 0.2499));
  EXPECT_EQ(s.travel_m, 0.0);
  set_drive(s, controller::Primitive::kPlusM);  // -y, away from the wall
  step(model, s, 1000);
  EXPECT_FALSE(s.blocked);
  EXPECT_LT(s.position.y(), 0.2499);
  EXPECT_GT(s.travel_m, 0.0);
}

TEST(World, ClearanceIsRimToBodyAndNegativeInContact) {
  WorldModel model;
  model.humans.emplace_back(walker({1.0, 0.0}, {}));  // radius 0.2 m
  WorldState s = make_state(model, 1);
  EXPECT_NEAR(clearance_m(model, s), 0.55, 1e-12);     // 1 - 0.25 - 0.2
  EXPECT_NEAR(arm_clearance_m(model, s), 0.8, 1e-12);  // upright tip over the centre
  s.humans[0] = {0.45, 0.0};
  EXPECT_NEAR(clearance_m(model, s), 0.0, 1e-12);  // touching
  s.humans[0] = {0.0, -0.35};
  EXPECT_NEAR(clearance_m(model, s), -0.1, 1e-12);  // overlapping by 10 cm
  WorldModel empty;
  EXPECT_EQ(clearance_m(empty, make_state(empty, 1)), std::numeric_limits<double>::infinity());
}

TEST(World, PersonFromBaseGivesEachClearanceAndTheWayToThePerson) {
  WorldModel model;
  model.humans.emplace_back(walker({1.0, 0.0}, {}));   // radius 0.2 m
  model.humans.emplace_back(walker({0.0, -2.0}, {}));  // 2 m below
  WorldState s = make_state(model, 1);
  s.position = {0.0, 1.0};  // 1.414 m from the first, 3 m from the second
  std::vector<PersonFromBase> from(2);
  EXPECT_EQ(clearance_m(model, s, from), clearance_m(model, s));
  EXPECT_NEAR(from[0].edge_m, std::sqrt(2.0) - 0.45, 1e-12);
  EXPECT_NEAR(from[0].toward.x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(from[0].toward.y(), -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(from[1].edge_m, 2.55, 1e-12);  // 3 - 0.25 - 0.2
  EXPECT_EQ(from[1].toward, Vec2(0.0, -1.0));
  s.humans[0] = s.position;  // centres coincide: no direction
  EXPECT_EQ(person_from_base(model, s, 0).toward, Vec2(0.0, 0.0));
  EXPECT_NEAR(person_from_base(model, s, 0).edge_m, -0.45, 1e-12);
}

TEST(World, AdvanceIsStepsOfAtMostTheMaxStep) {
  WorldModel model;
  model.humans.emplace_back(walker({1.0, 0.0}, {go({-1.0, 0.0}, 1.2)}));
  WorldState a = make_state(model, 1), b = make_state(model, 1);
  set_drive(a, controller::Primitive::kPlusL);
  set_drive(b, controller::Primitive::kPlusL);
  advance(model, a, 2500);
  step(model, b, 1000);
  step(model, b, 1000);
  step(model, b, 500);
  EXPECT_EQ(a.t_us, 2500);
  EXPECT_EQ(a.position, b.position);  // bit for bit
  EXPECT_EQ(a.wheel_mps, b.wheel_mps);
  EXPECT_EQ(a.humans[0], b.humans[0]);
}

// A noisy, lossy sensor in front of a person; the robot turning so the geometry changes.
struct NoisyRun {
  std::vector<std::optional<double>> readings;
  WorldState state;
};

NoisyRun noisy_run(uint64_t seed) {
  WorldModel model;
  model.sonar.noise_sd_m = 0.01;
  model.sonar.dropout_prob = 0.3;
  model.humans.emplace_back(walker({std::cos(30 * kDeg), std::sin(30 * kDeg)}, {}));
  NoisyRun out{{}, make_state(model, seed)};
  out.state.drive = {30, 30, 30};  // a slow spin in place, past the 20 % deadband
  for (int i = 0; i < 50; ++i) {
    out.readings.push_back(ping(model, out.state, 0).range_m);
    advance(model, out.state, 10'000);
  }
  return out;
}

TEST(World, OneSeedGivesOneRunBitForBit) {
  const NoisyRun a = noisy_run(42), b = noisy_run(42);
  EXPECT_EQ(a.readings, b.readings);
  EXPECT_EQ(a.state.position, b.state.position);
  EXPECT_EQ(a.state.heading_rad, b.state.heading_rad);
  EXPECT_EQ(a.state.rng, b.state.rng);
  // and the stream matters: another seed hears differently
  EXPECT_NE(noisy_run(43).readings, a.readings);
}

TEST(World, EveryPingDrawsThreeNumbersWhateverTheSettings) {
  for (const double dropout : {0.0, 1.0}) {
    WorldModel model;
    model.sonar.dropout_prob = dropout;
    WorldState s = make_state(model, 5);
    std::mt19937_64 expected = s.rng;
    expected.discard(3);
    ping(model, s, 2);
    EXPECT_EQ(s.rng, expected) << "dropout " << dropout;
  }
}

}  // namespace
}  // namespace hribench::sim
