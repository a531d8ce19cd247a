// The adaptive world step against the fixed 1 ms reference with reactive people while the
// robot moves (docs/performance.md, docs/people.md): untraced, a long step may carry a
// base translating at constant wheel speeds among social-force and ORCA walkers, and one
// whose wheel lags or that may turn, moved in the reference's own robot steps (before the
// social force's dead band and the step-end samples at the last of those steps,
// reactive-4, -24 and -32 below left the reference with them). On crowds walking through the
// robot (the benchmark's lanes) under both paper algorithms and on random reactive
// scenarios under every algorithm, both steps give the same pings, loops, actuator
// commands at the same microseconds and missed pings; the least clearances agree within
// 1 mm, the timed metrics within 2 ms and every person's mean speed within 1 mm/s.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/step_fidelity.h"
#include "crowd_scenario.h"
#include "hribench/core/runner.h"

namespace hribench::core {
namespace {

using step_fidelity::run_as;

// step_fidelity::expect_faithful, and the same time not moving to the microsecond: among
// reactive people a long step whose robot velocity varies (a wheel lags, the base may
// turn) moves the robot in the reference's own steps and counts that time in them
// (Metrics::ReferenceSteps), and every other long step holds the robot at rest or at a
// constant velocity. Not so among scripted people, where a lagging base's long step is one
// step (step_fidelity_test leaves the time not moving out).
void expect_faithful_among_reactive(const RunOutput& ref, const RunOutput& fast,
                                    const std::string& what) {
  step_fidelity::expect_faithful(ref, fast, what);
  EXPECT_EQ(ref.summary.time_not_moving_s, fast.summary.time_not_moving_s) << what;
}

// The benchmark's clear lanes: the robot stands, and social-force neighbours walking opposite
// ways meet and stand pressed into each other until their model turns them (held pairs:
// the adaptive step takes long steps across them, docs/people.md).
TEST(PeopleStepFidelity, CrowdsInClearLanes) {
  for (const auto model : {sim::HumanModelKind::kSocialForce, sim::HumanModelKind::kOrca}) {
    for (const int n : {6, 20}) {
      const Scenario s = crowd_scenario(n, model, true);
      expect_faithful_among_reactive(
          run_as(s, StepMode::kReference), run_as(s, StepMode::kAdaptive),
          std::to_string(n) + (model == sim::HumanModelKind::kOrca ? " orca" : " sf") + " clear");
    }
  }
}

TEST(PeopleStepFidelity, CrowdsThroughTheMovingRobot) {
  for (const auto model : {sim::HumanModelKind::kSocialForce, sim::HumanModelKind::kOrca}) {
    for (const auto id :
         {controller::AlgorithmId::kBaseFirst, controller::AlgorithmId::kArmFirst}) {
      for (const int n : {1, 6}) {
        const Scenario s = crowd_scenario(n, model, false, id);
        expect_faithful_among_reactive(
            run_as(s, StepMode::kReference), run_as(s, StepMode::kAdaptive),
            std::to_string(n) + (model == sim::HumanModelKind::kOrca ? " orca " : " sf ") +
                controller::algorithm_name(id));
      }
    }
  }
}

// A random reactive scenario: one to four people (social-force or ORCA, the robot as an
// agent, an obstacle or ignored, social-force people with a random behaviour) starting 0.8
// to 3 m away, walking two to five legs to points up to 3.5 m away with waits between,
// sometimes a wall 3 m off, sensor noise on or off, a random algorithm.
Scenario random_reactive(std::mt19937_64& rng, int index) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scenario s;
  s.name = "reactive-" + std::to_string(index);
  s.duration_s = 20.0;
  s.seed = rng() % 1000 + 1;
  s.robot.algorithm = static_cast<controller::AlgorithmId>(rng() % controller::kNumAlgorithms);
  if (u(rng) < 0.5) s.sensors.noise_sd_m = 0.01;
  const auto polar = [&](double r0, double r1) {
    const double r = r0 + (r1 - r0) * u(rng), b = 2.0 * 3.141592653589793 * u(rng);
    return sim::Vec2(r * std::cos(b), r * std::sin(b));
  };
  const int people = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < people; ++k) {
    sim::HumanSpec h;
    h.start = polar(0.8, 3.0);
    const bool orca = u(rng) < 0.5;
    h.model = orca ? sim::HumanModelKind::kOrca : sim::HumanModelKind::kSocialForce;
    h.desired_speed_mps = (orca ? 0.6 : 0.8) + 0.6 * u(rng);
    h.robot_as = static_cast<sim::RobotAs>(rng() % 3);
    if (!orca) h.behavior = static_cast<sim::Behavior>(rng() % 6);
    const int legs = 2 + static_cast<int>(rng() % 4);
    for (int i = 0; i < legs; ++i) {
      sim::Leg leg;
      if (u(rng) < 0.2) {
        leg.is_wait = true;
        leg.wait_s = 0.5 + 2.0 * u(rng);
      } else {
        leg.target = polar(0.5, 3.5);
      }
      h.path.push_back(leg);
    }
    s.humans.push_back(h);
  }
  if (u(rng) < 0.3) s.obstacles.push_back({{-5.0, 3.0}, {5.0, 3.2}});
  return s;
}

TEST(PeopleStepFidelity, TwoHundredRandomReactiveScenarios) {
  std::mt19937_64 rng(9);
  for (int i = 0; i < 200; ++i) {
    const Scenario s = random_reactive(rng, i);
    expect_faithful_among_reactive(run_as(s, StepMode::kReference), run_as(s, StepMode::kAdaptive),
                                   s.name);
  }
}

}  // namespace
}  // namespace hribench::core
