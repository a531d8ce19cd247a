// The adaptive world step against the fixed 1 ms reference with reactive people while the
// robot moves (docs/performance.md, docs/people.md): untraced, a long step may carry a
// base translating at constant wheel speeds among social-force and ORCA walkers (while a
// wheel lags, reactive people keep the grid: with the lag's 10 ms steps, reactive-24, -32
// and -98 below left the reference). On crowds walking through the
// robot (the benchmark's lanes) under both paper algorithms and on random reactive
// scenarios under every algorithm, both steps give the same pings, loops, actuator
// commands at the same microseconds and missed pings; the least clearances agree within
// 1 mm, the timed metrics within 2 ms and every person's mean speed within 1 mm/s.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/core/runner.h"

namespace hribench::core {
namespace {

RunOutput run_as(Scenario s, StepMode mode) {
  s.step_mode = mode;
  return run_native(s, false);
}

// Adds a failure naming `what` for each way the adaptive run left the reference.
void expect_faithful(const RunOutput& ref, const RunOutput& fast, const std::string& what) {
  SCOPED_TRACE(what);
  const Summary &a = ref.summary, &b = fast.summary;
  EXPECT_EQ(a.pings, b.pings);
  EXPECT_EQ(a.loops, b.loops);
  ASSERT_EQ(ref.events.size(), fast.events.size());
  for (size_t i = 0; i < ref.events.size(); ++i) {
    const ActuatorEvent &x = ref.events[i], &y = fast.events[i];
    EXPECT_EQ(x.t_us, y.t_us) << "event " << i;
    EXPECT_EQ(x.kind, y.kind) << "event " << i;
    EXPECT_EQ(x.arm, y.arm) << "event " << i;
    EXPECT_EQ(0, std::memcmp(x.drive, y.drive, sizeof x.drive)) << "event " << i;
  }
  ASSERT_EQ(ref.missed_pings.size(), fast.missed_pings.size());
  for (size_t i = 0; i < ref.missed_pings.size(); ++i) {
    EXPECT_EQ(ref.missed_pings[i].t_us, fast.missed_pings[i].t_us);
    EXPECT_EQ(ref.missed_pings[i].sensor, fast.missed_pings[i].sensor);
  }
  EXPECT_NEAR(a.min_clearance_m, b.min_clearance_m, 1e-3);
  EXPECT_NEAR(a.min_arm_clearance_m, b.min_arm_clearance_m, 1e-3);
  EXPECT_EQ(a.contacts, b.contacts);
  EXPECT_NEAR(a.contact_time_s, b.contact_time_s, 2e-3);
  EXPECT_EQ(a.intrusions, b.intrusions);
  EXPECT_NEAR(a.time_unsafe_s, b.time_unsafe_s, 2e-3);
  EXPECT_NEAR(a.ssm_violation_time_s, b.ssm_violation_time_s, 2e-3);
  EXPECT_NEAR(a.min_ssm_margin_m, b.min_ssm_margin_m, 1e-3);
  EXPECT_EQ(a.min_time_to_collision_s.has_value(), b.min_time_to_collision_s.has_value());
  if (a.min_time_to_collision_s && b.min_time_to_collision_s) {
    EXPECT_NEAR(*a.min_time_to_collision_s, *b.min_time_to_collision_s,
                std::max(2e-3, 1e-3 * *a.min_time_to_collision_s));
  }
  EXPECT_NEAR(a.path_length_m, b.path_length_m, 1e-3);
  ASSERT_EQ(a.avg_speed_mps.size(), b.avg_speed_mps.size());
  for (size_t h = 0; h < a.avg_speed_mps.size(); ++h) {
    EXPECT_NEAR(a.avg_speed_mps[h], b.avg_speed_mps[h], 1e-3) << "person " << h;
  }
}

// n people walking back and forth across a 10 m x 6 m room in lanes through the robot,
// neighbours opposite ways (benchmarks/people_benchmark.cpp's crowd).
Scenario crowd(int n, sim::HumanModelKind model, controller::AlgorithmId algorithm) {
  Scenario s;
  s.name = "crowd";
  s.duration_s = 60.0;
  s.robot.algorithm = algorithm;
  for (int i = 0; i < n; ++i) {
    sim::HumanSpec h;
    const double y = -2.5 + 5.0 * (i + 0.5) / n, x = i % 2 == 0 ? -4.5 : 4.5;
    h.start = {x, y};
    h.model = model;
    h.desired_speed_mps = model == sim::HumanModelKind::kOrca ? 1.0 : 1.2;
    sim::Leg there, back;
    there.target = {-x, y};
    back.target = {x, y};
    for (int k = 0; k < 4; ++k) {
      h.path.push_back(there);
      h.path.push_back(back);
    }
    s.humans.push_back(h);
  }
  s.obstacles.push_back({{-6.0, 3.0}, {6.0, 3.2}});
  s.obstacles.push_back({{-6.0, -3.2}, {6.0, -3.0}});
  return s;
}

TEST(PeopleStepFidelity, CrowdsThroughTheMovingRobot) {
  for (const auto model : {sim::HumanModelKind::kSocialForce, sim::HumanModelKind::kOrca}) {
    for (const auto id :
         {controller::AlgorithmId::kBaseFirst, controller::AlgorithmId::kArmFirst}) {
      for (const int n : {1, 6}) {
        const Scenario s = crowd(n, model, id);
        expect_faithful(run_as(s, StepMode::kReference), run_as(s, StepMode::kAdaptive),
                        std::to_string(n) +
                            (model == sim::HumanModelKind::kOrca ? " orca " : " sf ") +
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
    expect_faithful(run_as(s, StepMode::kReference), run_as(s, StepMode::kAdaptive), s.name);
  }
}

}  // namespace
}  // namespace hribench::core
