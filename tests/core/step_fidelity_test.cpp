// The adaptive world step against the fixed 1 ms reference (docs/performance.md): on every
// shipped scenario under every algorithm, and on 200 random scripted scenarios, both give
// the same pings, the same actuator commands at the same microseconds and the same missed
// pings; the least clearances agree within 1 mm, the contact times within 2 ms and the
// least time to collision within 2 ms or 0.1 %.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/step_fidelity.h"
#include "hribench/core/robot_params.h"
#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/core/world_driver.h"
#include "test_support.h"

namespace hribench::core {
namespace {

namespace fs = std::filesystem;

using step_fidelity::expect_faithful;
using step_fidelity::run_as;

std::vector<fs::path> all_shipped() {
  std::vector<fs::path> out;
  for (const char* dir : {"scenarios", "scenarios/people", "scenarios/faults"}) {
    for (const auto& e : fs::directory_iterator(test_support::source_dir() / dir)) {
      if (e.path().extension() == ".yaml") out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every algorithm of this build: the adaptive step is faithful under each (the world's
// state at every step end is the reference's to the bit, so an algorithm sees the same
// world; only the metrics' integrals over a long step could differ).
std::vector<controller::AlgorithmId> every_algorithm() {
  std::vector<controller::AlgorithmId> out;
  for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
    out.push_back(static_cast<controller::AlgorithmId>(i));
  }
  return out;
}

TEST(StepFidelity, EveryShippedScenarioUnderEveryAlgorithm) {
  const std::vector<fs::path> files = all_shipped();
  ASSERT_GE(files.size(), 15u);
  for (const fs::path& file : files) {
    Scenario s = load_scenario_file(file.string());
    for (const controller::AlgorithmId id : every_algorithm()) {
      // keeps only the parameters this algorithm declares (paper scenarios set the paper's
      // robot.safe_distance_m, which ssm does not have)
      (void)switch_algorithm(s.robot, id);
      expect_faithful(
          run_as(s, StepMode::kReference), run_as(s, StepMode::kAdaptive),
          file.filename().string() + " " + controller::algorithm_name(s.robot.algorithm));
    }
  }
}

// A random scripted scenario: one to three people starting 0.6 to 2.9 m away, two to five
// legs at 0.1 to 1.6 m/s to points up to 3.5 m away with waits between, sometimes a wall
// 3 m off that some legs walk into, sensor noise on or off.
Scenario random_scenario(std::mt19937_64& rng, int index) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scenario s;
  s.name = "random-" + std::to_string(index);
  s.duration_s = 20.0;
  s.seed = rng() % 1000 + 1;
  const std::vector<controller::AlgorithmId> algorithms = every_algorithm();
  s.robot.algorithm = algorithms[rng() % algorithms.size()];
  if (u(rng) < 0.5) s.sensors.noise_sd_m = 0.01;
  const int people = 1 + static_cast<int>(rng() % 3);
  const auto polar = [&](double r0, double r1) {
    const double r = r0 + (r1 - r0) * u(rng), b = 2.0 * 3.141592653589793 * u(rng);
    return sim::Vec2(r * std::cos(b), r * std::sin(b));
  };
  for (int k = 0; k < people; ++k) {
    sim::HumanSpec h;
    h.radius_m = 0.15 + 0.1 * u(rng);
    h.start = polar(0.6, 2.9);
    const int legs = 2 + static_cast<int>(rng() % 4);
    for (int i = 0; i < legs; ++i) {
      sim::Leg leg;
      if (u(rng) < 0.25) {
        leg.is_wait = true;
        leg.wait_s = 0.5 + 3.0 * u(rng);
      } else {
        leg.target = polar(0.3, 3.5);
        leg.speed_mps = 0.1 + 1.5 * u(rng);
      }
      h.path.push_back(leg);
    }
    s.humans.push_back(h);
  }
  if (u(rng) < 0.3) s.obstacles.push_back({{-5.0, 3.0}, {5.0, 3.2}});
  return s;
}

TEST(StepFidelity, TwoHundredRandomScriptedScenarios) {
  std::mt19937_64 rng(14);
  for (int i = 0; i < 200; ++i) {
    const Scenario s = random_scenario(rng, i);
    expect_faithful(run_as(s, StepMode::kReference), run_as(s, StepMode::kAdaptive), s.name);
  }
}

TEST(StepFidelity, TraceRowsFallAtTheLogTimesWithTheReferenceValues) {
  const Scenario s =
      load_scenario_file((test_support::source_dir() / "scenarios" / "paper-s1.yaml").string());
  const RunOutput ref = run_as(s, StepMode::kReference, true);
  const RunOutput fast = run_as(s, StepMode::kAdaptive, true);
  ASSERT_EQ(ref.trace.size(), fast.trace.size());
  for (size_t i = 0; i < ref.trace.size(); ++i) {
    ASSERT_EQ(ref.trace[i].t_us, fast.trace[i].t_us);
    ASSERT_EQ(ref.trace[i].people_m.size(), fast.trace[i].people_m.size());
    for (size_t h = 0; h < ref.trace[i].people_m.size(); ++h) {
      EXPECT_NEAR((ref.trace[i].people_m[h] - fast.trace[i].people_m[h]).norm(), 0.0, 1e-9);
    }
  }
}

TEST(StepFidelity, ReactivePeopleAreWhereTheReferencePutsThemToTheBit) {
  // a reactive person walks its straight piece as a function of time (PersonState::
  // piece_from_m), so a long step across a piece ends where the 1 ms steps end, exactly
  for (const char* name : {"crowd.yaml", "orca-crossing.yaml", "scared.yaml"}) {
    const Scenario s =
        load_scenario_file((test_support::source_dir() / "scenarios" / "people" / name).string());
    const RunOutput ref = run_as(s, StepMode::kReference, true);
    const RunOutput fast = run_as(s, StepMode::kAdaptive, true);
    ASSERT_EQ(ref.trace.size(), fast.trace.size()) << name;
    for (size_t i = 0; i < ref.trace.size(); ++i) {
      ASSERT_EQ(ref.trace[i].t_us, fast.trace[i].t_us) << name;
      ASSERT_TRUE(ref.trace[i].people_m == fast.trace[i].people_m)
          << name << " at " << ref.trace[i].t_us;
      ASSERT_TRUE(ref.trace[i].position_m == fast.trace[i].position_m)
          << name << " at " << ref.trace[i].t_us;
    }
    expect_faithful(ref, fast, name);
  }
}

TEST(StepFidelity, ReactivePeopleMeetAWallWhereTheReferenceMeetsIt) {
  // walkers heading for points behind a wall, 2.5 to 3.1 m from it: scripted ones, who
  // wait at the contact while their path leads on into it, and social-force ones running
  // at 3 m/s, whose goal force (12 m/s^2) beats the wall's (10 at contact). They are
  // stopped at the solid-body depth. A long step must end before a person could reach
  // the wall (the box's budget in the quiet horizon), or the contact would cut the move at
  // another point than the 1 ms steps do: every position in the trace is the reference's
  // within 1e-12 m (with scripted people among them a social-force walker's position can
  // round an ulp apart, 2e-16 m, before anyone nears the wall: seen, not taken apart). With
  // the box's budget left out the two part by 3e-11 m, then more
  Scenario s;
  s.name = "wall";
  s.duration_s = 12.0;
  s.obstacles.push_back({{-6.0, 1.5}, {6.0, 1.7}});
  for (int k = 0; k < 4; ++k) {
    sim::HumanSpec h;
    h.start = {-3.0 + 2.0 * k, -1.2 - 0.2 * k};
    h.model = k % 2 == 0 ? sim::HumanModelKind::kScripted : sim::HumanModelKind::kSocialForce;
    h.desired_speed_mps = 3.0;
    sim::Leg behind, back;
    behind.target = {h.start.x() + 1.0, 3.0};
    behind.speed_mps = k % 2 == 0 ? 0.6 + 0.2 * k : 0.0;
    back.target = h.start;
    h.path = {behind, back, behind};
    s.humans.push_back(h);
  }
  const RunOutput ref = run_as(s, StepMode::kReference, true);
  const RunOutput fast = run_as(s, StepMode::kAdaptive, true);
  ASSERT_EQ(ref.trace.size(), fast.trace.size());
  double nearest_wall_m = 1.0;
  for (size_t i = 0; i < ref.trace.size(); ++i) {
    ASSERT_EQ(ref.trace[i].t_us, fast.trace[i].t_us);
    for (size_t h = 0; h < ref.trace[i].people_m.size(); ++h) {
      ASSERT_LT((ref.trace[i].people_m[h] - fast.trace[i].people_m[h]).norm(), 1e-12)
          << "person " << h << " at " << ref.trace[i].t_us;
    }
    for (const sim::Vec2& p : ref.trace[i].people_m) {
      nearest_wall_m = std::min(nearest_wall_m, 1.5 - p.y() - 0.2);
    }
  }
  // they did reach the wall, to the solid-body rule's depth
  EXPECT_LT(nearest_wall_m, 1e-3);
  EXPECT_GT(nearest_wall_m, -sim::kContactDepth_m - 1e-9);
  expect_faithful(ref, fast, "wall");
}

// A scenario of `duration_s` with one person (radius 0.2 m) starting 3 m ahead of the
// robot and walking `path` (standing there when it is empty).
Scenario one_person(const std::string& name, double duration_s, std::vector<sim::Leg> path) {
  Scenario s;
  s.name = name;
  s.duration_s = duration_s;
  sim::HumanSpec h;
  h.start = {3.0, 0.0};
  h.path = std::move(path);
  s.humans.push_back(h);
  return s;
}

TEST(StepFidelity, AQuietRunTakesFarFewerSteps) {
  // a person waiting 3 m away for the whole run: nothing can change, so the adaptive run
  // reaches the same summary; the speed itself is benchmarked (benchmarks/), not timed here
  const Scenario s = one_person("still", 30.0, {});
  const RunOutput ref = run_as(s, StepMode::kReference), fast = run_as(s, StepMode::kAdaptive);
  expect_faithful(ref, fast, "still");
  EXPECT_NEAR(ref.summary.min_clearance_m, 3.0 - 0.2 - s.platform.base_radius_m, 1e-9);
  EXPECT_NEAR(fast.summary.min_clearance_m, 3.0 - 0.2 - s.platform.base_radius_m, 1e-9);
}

TEST(StepFidelity, AQuietAdvanceMovesTheClockAndTheWorldFollowsWhenRead) {
  // the person walks past 3 m away at 1 m/s: the world is quiet, so an untraced adaptive
  // run moves only its clock, and the world is there (the person where its path is at
  // 1.5 s) once read
  sim::Leg leg;
  leg.target = {3.0, 2.0};
  leg.speed_mps = 1.0;
  Scenario s = one_person("deferred", 10.0, {leg});
  s.step_mode = StepMode::kAdaptive;
  const sim::WorldModel model = s.world_model();
  WorldDriver world(s, model, false);
  world.metrics().on_loop(20000);  // a pass ended: T_r is known, so long steps may start
  world.advance_to(1500000);
  EXPECT_EQ(world.now_us(), 1500000);
  EXPECT_EQ(world.state().t_us, 1500000);
  EXPECT_NEAR((world.state().humans[0] - sim::Vec2(3.0, 1.5)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(world.finished());
  world.advance_to(20000000);  // clamped to the run's end
  EXPECT_TRUE(world.finished());
  EXPECT_EQ(world.finish(s).summary.duration_s, 10.0);
}

TEST(StepFidelity, ALongStepFindsTheArmsLeastBetweenItsEnds) {
  // the person walks past 3 m to the side of the upright arm, whose tip stands over the
  // base's centre: the least arm clearance, 3 - 0.2 m of body, falls at 2 s, between the
  // ends of a quiet long step, where only the step's own chord finds it
  sim::Leg leg;
  leg.target = {3.0, 2.0};
  leg.speed_mps = 1.0;
  Scenario s = one_person("past", 4.0, {leg});
  s.humans[0].start = {3.0, -2.0};
  s.step_mode = StepMode::kAdaptive;
  const sim::WorldModel model = s.world_model();
  WorldDriver world(s, model, false);
  world.metrics().on_loop(20000);
  world.advance_to(4000000);
  const Summary out = world.finish(s).summary;
  EXPECT_NEAR(out.min_arm_clearance_m, 2.8, 1e-9);
  EXPECT_NEAR(out.min_clearance_m, 2.8 - s.platform.base_radius_m, 1e-9);
}

}  // namespace
}  // namespace hribench::core
