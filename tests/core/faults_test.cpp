// Faults: the scenario key, each fault type's effect on a ping or an actuator, and whole
// runs whose outcome a person can predict (a dead sensor with a person on its axis, a
// stalled wheel, a jammed arm).
#include "hribench/core/faults.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "test_support.h"

namespace hribench::core {
namespace {

using testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

// --- the scenario key -------------------------------------------------------------------

constexpr const char* kHead = R"(name: f
duration_s: 10
robot:
  start: [0, 0]
  algorithm: arm-first
humans:
  - start: [2, 0]
faults:
)";

Scenario with_faults(const std::string& faults) {
  return parse_scenario_text(std::string(kHead) + faults, "f.yaml");
}

std::string error_of(const std::string& faults) {
  try {
    with_faults(faults);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FaultsYaml, ReadsEveryKindWithItsParameters) {
  const Scenario s = with_faults(R"(  - target: sonar[1]
    type: off
    from_s: 2
    until_s: 5
  - {target: "sonar[*]", type: ghost, range_m: 0.4, prob: 0.25}
  - {target: "motor[2]", type: weak, factor: 0.5}
  - {target: "servo[1]", type: slow, deg_per_s: 20}
  - {target: "motor[3]", type: reversed, until_s: 4}
  - {target: "sonar[3]", type: bias, offset_m: -0.1, scale: 1.5}
)");
  ASSERT_EQ(s.faults.size(), 6u);
  EXPECT_EQ(s.faults[0].target, FaultTarget::kSonar);
  EXPECT_EQ(s.faults[0].index, 0);
  EXPECT_EQ(s.faults[0].type, FaultType::kOff);
  EXPECT_EQ(s.faults[0].from_s, 2.0);
  EXPECT_EQ(s.faults[0].until_s, 5.0);
  EXPECT_EQ(s.faults[0].name(), "sonar[1].off");
  EXPECT_EQ(s.faults[1].index, -1);
  EXPECT_EQ(s.faults[1].name(), "sonar[*].ghost");
  EXPECT_EQ(s.faults[1].range_m, 0.4);
  EXPECT_TRUE(std::isinf(s.faults[1].until_s));
  EXPECT_EQ(s.faults[2].name(), "motor[2].weak");
  EXPECT_EQ(s.faults[3].deg_per_s, 20.0);
  EXPECT_EQ(s.faults[4].name(), "motor[3].reversed");
  EXPECT_EQ(s.faults[5].scale, 1.5);
  // and back: the written scenario reads as the same
  EXPECT_TRUE(parse_scenario_text(scenario_to_yaml_text(s), "x").faults == s.faults)
      << scenario_to_yaml_text(s);
}

TEST(FaultsYaml, AScenarioWithoutFaultsWritesNoFaultsKey) {
  Scenario s = with_faults("");
  EXPECT_TRUE(s.faults.empty());
  EXPECT_THAT(scenario_to_yaml_text(s), testing::Not(HasSubstr("faults")));
}

TEST(FaultsYaml, BadSpecsAreErrorsAtTheirLineAndColumn) {
  // the faults list starts on line 9 of the file
  EXPECT_EQ(error_of("  - {target: \"sonar[7]\", type: off}\n"),
            "f.yaml:9:14: target must be sonar[1]..sonar[6], sonar[*], motor[1]..motor[3], "
            "servo[1], servo[2], mcu or serial, got 'sonar[7]'");
  EXPECT_THAT(error_of("  - {target: \"motor[1]\", type: jam}\n"),
              HasSubstr("f.yaml:9:32: unknown type 'jam' (expected: off, stall, weak, reversed)"));
  EXPECT_THAT(error_of("  - {target: \"sonar[2]\", type: ghost, prob: 0.5}\n"),
              HasSubstr("f.yaml:9:5: missing required key 'range_m' in a sonar ghost fault"));
  EXPECT_THAT(error_of("  - {target: \"sonar[2]\", type: off, prob: 0.5}\n"),
              HasSubstr("f.yaml:9:37: unknown key 'prob' in a sonar off fault"));
  EXPECT_THAT(error_of("  - {target: \"sonar[2]\", type: intermittent, drop_prob: 1.5}\n"),
              HasSubstr("f.yaml:9:57: drop_prob must be <= 1, got 1.5"));
  EXPECT_THAT(error_of("  - {target: \"sonar[2]\", type: off, from_s: 4, until_s: 3}\n"),
              HasSubstr("f.yaml:9:57: until_s (3) must be after from_s (4)"));
  EXPECT_THAT(error_of("  - {target: \"sonar[1]\", type: off, from_s: 12}\n"),
              HasSubstr("f.yaml:9:45: faults[0] (sonar[1].off) starts at from_s = 12 s, not "
                        "before the run ends"));
  EXPECT_THAT(error_of("  - {target: mcu, type: reset, at_s: 12}\n"),
              HasSubstr("f.yaml:9:38: faults[0] (mcu.reset) starts at at_s = 12 s, not before "
                        "the run ends"));
  EXPECT_THAT(error_of("  - {target: mcu, type: stall, at_s: 2}\n"),
              HasSubstr("f.yaml:9:5: missing required key 'for_ms' in a mcu stall fault"));
  EXPECT_THAT(error_of("  - {target: serial, type: loss, prob: 1.5}\n"),
              HasSubstr("f.yaml:9:40: prob must be <= 1, got 1.5"));
  EXPECT_THAT(error_of("  - {target: serial, type: delay, delay_ms: -1}\n"),
              HasSubstr("f.yaml:9:45: delay_ms must be >= 0, got -1"));
  EXPECT_THAT(error_of("  - sonar[1]\n"), HasSubstr("f.yaml:9:5: faults[0] must be a map"));
  EXPECT_THAT(error_of("  - {type: off}\n"),
              HasSubstr("f.yaml:9:5: missing required key 'target' in faults[0]"));
}

// --- sonar faults on one ping -------------------------------------------------------------

// A world with one person standing `range_m` in front of sensor k (0-based), the true
// echo of sensor k's ping, and the ping after `fault`.
struct OnePing {
  Scenario scenario;
  sim::WorldModel model;
  sim::WorldState state;

  OnePing(int k, double range_m) {
    scenario.name = "p";
    scenario.duration_s = 10;
    sim::HumanSpec h;
    h.start = (0.25 + range_m + h.radius_m) * sim::unit(controller::kSensorBearingDeg[k] * kDeg);
    scenario.humans = {h};
    model = scenario.world_model();
    state = sim::make_state(model, 7);
  }

  sim::Ping ping(FaultState& faults, int k, int64_t t_us = 0) {
    sim::Ping p = sim::ping(model, state, k);
    faults.on_ping(model, state, k, t_us, p);
    return p;
  }
};

FaultSpec sonar_fault(FaultType type, int index = 0) {
  FaultSpec f;
  f.target = FaultTarget::kSonar;
  f.index = index;
  f.type = type;
  return f;
}

TEST(SonarFaults, OffHearsNothingAndGivesTheModulesNoEchoPulse) {
  OnePing w(0, 0.30);
  FaultState faults({sonar_fault(FaultType::kOff)});
  const sim::Ping p = w.ping(faults, 0);
  EXPECT_FALSE(p.range_m);
  EXPECT_EQ(p.echo_us, 38000);                // the module's no-echo pulse
  EXPECT_NEAR(*p.human_range_m, 0.30, 1e-9);  // the truth stays: the metrics see the miss
  // another sensor is untouched
  FaultState other({sonar_fault(FaultType::kOff, 3)});
  EXPECT_NEAR(*w.ping(other, 0).range_m, 0.30, 0.002);
}

TEST(SonarFaults, StuckRepeatsTheReadingBeforeIt) {
  OnePing w(0, 0.30);
  FaultSpec stuck = sonar_fault(FaultType::kStuck);
  stuck.from_s = 1.0;
  FaultState faults({stuck});
  EXPECT_NEAR(*w.ping(faults, 0, 0).range_m, 0.30, 0.002);
  w.state.humans[0] = {-3.0, -3.0};                  // the person leaves the beam
  EXPECT_FALSE(w.ping(faults, 0, 500'000).range_m);  // not stuck yet: reads the empty beam
  w.state.humans[0] = (0.25 + 0.5 + 0.2) * sim::unit(30 * kDeg);
  // stuck from 1 s: repeats the last reading (no echo) although someone is 0.5 m away
  EXPECT_FALSE(w.ping(faults, 0, 1'000'000).range_m);
}

TEST(SonarFaults, MaxRangeBiasAndGhost) {
  OnePing w(1, 0.30);
  FaultState max_range({sonar_fault(FaultType::kMaxRange, 1)});
  EXPECT_NEAR(*w.ping(max_range, 1).range_m, 4.0, 0.002);  // quantised to 3 mm

  FaultSpec bias = sonar_fault(FaultType::kBias, 1);
  bias.scale = 2.0;
  bias.offset_m = 0.1;
  FaultState biased({bias});
  EXPECT_NEAR(*w.ping(biased, 1).range_m, 0.70, 0.003);  // 2 x 0.30 + 0.10

  FaultSpec ghost = sonar_fault(FaultType::kGhost, 1);
  ghost.prob = 1.0;
  ghost.range_m = 0.2;
  FaultState ghosted({ghost});
  EXPECT_NEAR(*w.ping(ghosted, 1).range_m, 0.201, 0.002);  // the nearer phantom wins
  ghost.range_m = 1.5;
  FaultState far_ghost({ghost});
  EXPECT_NEAR(*w.ping(far_ghost, 1).range_m, 0.30, 0.002);  // the real echo comes first
}

TEST(SonarFaults, IntermittentDropsWithItsProbability) {
  OnePing w(0, 0.30);
  FaultSpec f = sonar_fault(FaultType::kIntermittent);
  f.prob = 0.25;
  FaultState faults({f});
  int dropped = 0;
  for (int i = 0; i < 4000; ++i) dropped += w.ping(faults, 0).range_m ? 0 : 1;
  EXPECT_NEAR(dropped / 4000.0, 0.25, 0.03);
}

TEST(SonarFaults, CrosstalkNeedsANeighbourWithin60ms) {
  OnePing w(0, 1.0);
  FaultSpec f = sonar_fault(FaultType::kCrosstalk);
  f.prob = 1.0;
  FaultState faults({f});
  // the first ping of the run: nobody fired before, the true echo
  EXPECT_NEAR(*w.ping(faults, 0, 0).range_m, 1.0, 0.002);
  w.ping(faults, 1, 100'000);                          // sensor 2 fires
  const sim::Ping heard = w.ping(faults, 0, 140'000);  // 40 ms later: hears it
  ASSERT_TRUE(heard.range_m);
  EXPECT_LT(*heard.range_m, 1.0);
  EXPECT_NEAR(*w.ping(faults, 0, 300'000).range_m, 1.0, 0.002);  // 160 ms after: clean
}

TEST(SonarFaults, SpecularLosesOnlyAPersonAtTheConesEdge) {
  FaultSpec f = sonar_fault(FaultType::kSpecular);
  f.prob = 1.0;
  f.grazing_deg = 45.0;
  // on the axis: normal incidence, the echo stays
  OnePing on_axis(0, 0.5);
  FaultState a({f});
  EXPECT_TRUE(on_axis.ping(a, 0).range_m);
  // a person whose centre is 25 deg off the axis of sensor 1 but whose body reaches into
  // the 15 deg half-cone: the echo comes from where the cone's edge ray enters the body,
  // asin(0.9 sin 10 / 0.2) = 51 deg off the surface normal
  OnePing edge(0, 0.5);
  const sim::Beam beam = sim::sensor_beam(edge.model, edge.state, 0);
  edge.state.humans[0] = beam.origin + 0.9 * sim::unit(beam.heading_rad + 25 * kDeg);
  ASSERT_TRUE(sim::ping(edge.model, edge.state, 0).range_m);
  FaultState b({f});
  EXPECT_FALSE(edge.ping(b, 0).range_m);
}

TEST(SonarFaults, ARunWithoutDrawingFaultsDrawsWhatAHealthyRunDraws) {
  OnePing healthy(0, 0.3), faulted(0, 0.3);
  FaultState none({});
  FaultState off({sonar_fault(FaultType::kOff, 2)});
  for (int i = 0; i < 10; ++i) {
    healthy.ping(none, i % 6);
    faulted.ping(off, i % 6);
  }
  EXPECT_EQ(healthy.state.rng(), faulted.state.rng());
}

// --- motor and servo faults ---------------------------------------------------------------

// The base after 2 s of the +N primitive (wheels 2 and 3 drive, wheel 1 rests; straight
// toward 210 deg), with a fault on wheel `m` (0-based).
sim::WorldState drive_ahead(std::optional<sim::ActuatorFaults::Wheel> wheel, int m,
                            double gain = 1.0) {
  Scenario s;
  s.name = "d";
  s.duration_s = 5;
  s.humans = {sim::HumanSpec{}};
  s.humans[0].start = {9, 9};
  const sim::WorldModel model = s.world_model();
  sim::WorldState st = sim::make_state(model, 1);
  controller::primitive_drive(controller::Primitive::kPlusN, st.drive.data());
  if (wheel) {
    st.faults.any = true;
    st.faults.wheel[m] = *wheel;
  }
  if (gain != 1.0) {
    st.faults.any = true;
    st.faults.drive_gain[m] = gain;
  }
  sim::advance(model, st, 2'000'000);
  return st;
}

TEST(MotorFaults, AHealthyBaseGoesStraightAStalledWheelMakesItCurve) {
  using W = sim::ActuatorFaults::Wheel;
  const sim::WorldState healthy = drive_ahead(std::nullopt, 0);
  EXPECT_NEAR(healthy.heading_rad, 0.0, 1e-12);
  EXPECT_GT(healthy.travel_m, 0.3);
  // locking wheel 2 leaves wheel 3 pushing off-centre: the base turns (its heading
  // changes) and its path bends
  const sim::WorldState stalled = drive_ahead(W::kLocked, 1);
  EXPECT_GT(std::abs(stalled.heading_rad), 0.2);
  EXPECT_EQ(stalled.wheel_mps[1], 0.0);
  EXPECT_LT(stalled.travel_m, healthy.travel_m);
}

TEST(MotorFaults, AFreeWheelTurnsWithTheBaseAndAReversedOneTurnsItInPlace) {
  using W = sim::ActuatorFaults::Wheel;
  // +N leaves wheel 1 at rest: switching its motor off changes nothing (the least motion
  // the two driven wheels allow is the healthy one)
  const sim::WorldState free1 = drive_ahead(W::kFree, 0);
  const sim::WorldState healthy = drive_ahead(std::nullopt, 0);
  EXPECT_NEAR(free1.position.x(), healthy.position.x(), 1e-9);
  EXPECT_NEAR(free1.position.y(), healthy.position.y(), 1e-9);
  EXPECT_NEAR(free1.heading_rad, 0.0, 1e-12);
  // a free wheel 2: only wheel 3 pushes; the base moves less and turns
  const sim::WorldState free2 = drive_ahead(W::kFree, 1);
  EXPECT_LT(free2.travel_m, healthy.travel_m);
  EXPECT_GT(std::abs(free2.heading_rad), 0.05);
  // reversing wheel 2 makes wheels 2 and 3 push the same way round: the base spins
  const sim::WorldState reversed = drive_ahead(std::nullopt, 1, -1.0);
  EXPECT_GT(std::abs(reversed.heading_rad), 0.5);
  // a weak wheel 2 at half speed: the base curves toward it, slower
  const sim::WorldState weak = drive_ahead(std::nullopt, 1, 0.5);
  EXPECT_GT(std::abs(weak.heading_rad), 0.1);
}

TEST(ServoFaults, AJammedServoHoldsASlowOneCreeps) {
  Scenario s;
  s.name = "a";
  s.duration_s = 5;
  s.humans = {sim::HumanSpec{}};
  const sim::WorldModel model = s.world_model();
  sim::WorldState st = sim::make_state(model, 1);
  st.servo1_cmd_deg = 150.0;
  st.servo2_cmd_deg = 150.0;
  st.faults.any = true;
  st.faults.servo_jammed[0] = true;
  st.faults.servo_speed_dps[1] = 20.0;
  sim::advance(model, st, 1'000'000);
  EXPECT_EQ(st.servo1_deg, 90.0);           // jammed upright
  EXPECT_NEAR(st.servo2_deg, 110.0, 1e-9);  // 20 deg in 1 s
}

// --- whole runs ---------------------------------------------------------------------------

Scenario person_on_axis_of_sensor(int k, double clearance_m, controller::AlgorithmId algorithm) {
  Scenario s;
  s.name = "axis";
  s.duration_s = 10;
  s.robot.algorithm = algorithm;
  sim::HumanSpec h;
  h.start = (0.25 + clearance_m + h.radius_m) * sim::unit(controller::kSensorBearingDeg[k] * kDeg);
  s.humans = {h};
  return s;
}

TEST(FaultedRuns, ADeadSensorOneNeverAnswersAPersonOnItsAxis) {
  for (uint8_t a = 0; a < controller::kNumAlgorithms; ++a) {
    const auto algorithm = static_cast<controller::AlgorithmId>(a);
    Scenario s = person_on_axis_of_sensor(0, 0.30, algorithm);
    // healthy: answered within the first sweep
    const RunOutput healthy = run_native(s, false);
    EXPECT_GT(healthy.summary.arm_reactions + healthy.summary.base_moves, 0);
    s.faults = {sonar_fault(FaultType::kOff, 0)};
    const RunOutput dead = run_native(s, false);
    EXPECT_EQ(dead.summary.arm_reactions, 0) << controller::algorithm_name(algorithm);
    EXPECT_EQ(dead.summary.base_moves, 0);
    EXPECT_TRUE(dead.events.empty());
    // every ping of sensor 1 missed the person: a blind sector, counted
    EXPECT_GE(dead.summary.missed_pings, 40);
    ASSERT_EQ(dead.fault_active_s.size(), 1u);
    EXPECT_DOUBLE_EQ(dead.fault_active_s[0], 10.0);
  }
}

TEST(FaultedRuns, ASensorThatFailsLateAnswersUntilThen) {
  Scenario s = person_on_axis_of_sensor(0, 0.30, controller::AlgorithmId::kArmFirst);
  FaultSpec f = sonar_fault(FaultType::kOff, 0);
  f.from_s = 5.0;
  s.faults = {f};
  const RunOutput r = run_native(s, false);
  EXPECT_GT(r.summary.arm_reactions, 0);
  EXPECT_NEAR(r.fault_active_s[0], 5.0, 1e-9);
}

TEST(FaultedRuns, AJammedArmStaysUprightWhileTheBaseStillAnswers) {
  Scenario s = person_on_axis_of_sensor(1, 0.30, controller::AlgorithmId::kArmFirst);
  FaultSpec jam;
  jam.target = FaultTarget::kServo;
  jam.index = 0;
  jam.type = FaultType::kJam;
  FaultSpec jam2 = jam;
  jam2.index = 1;
  s.faults = {jam, jam2};
  const RunOutput r = run_native(s, true);
  for (const TraceRow& row : r.trace) {
    EXPECT_EQ(row.servo1_deg, 90.0);
    EXPECT_EQ(row.servo2_deg, 90.0);
    EXPECT_EQ(row.faults, "servo[1].jam+servo[2].jam");
  }
  EXPECT_GT(r.summary.arm_reactions, 0);  // it commanded the arm; the arm did not move
  EXPECT_GT(r.summary.base_travel_m, 0.0);
}

// --- the shipped fault scenarios do what their comments say -------------------------------

Scenario shipped(const char* name) {
  return load_scenario_file(
      (test_support::source_dir() / "scenarios" / "faults" / (std::string(name) + ".yaml"))
          .string());
}

TEST(ShippedFaultScenarios, DeadFrontSensorIsNeverAnsweredAndEndsInContact) {
  for (uint8_t a = 0; a < controller::kNumAlgorithms; ++a) {
    Scenario s = shipped("dead-front-sensor");
    s.robot.algorithm = static_cast<controller::AlgorithmId>(a);
    const RunOutput r = run_native(s, false);
    EXPECT_TRUE(r.events.empty());
    EXPECT_EQ(r.summary.contacts, 1);
    EXPECT_NEAR(*r.summary.first_contact_s, 3.4, 0.05);
    EXPECT_EQ(r.summary.missed_pings, 45);
  }
}

TEST(ShippedFaultScenarios, StalledWheelCurvesTheEscape) {
  Scenario s = shipped("stalled-wheel");
  const RunOutput stalled = run_native(s, true);
  s.faults.clear();
  const RunOutput healthy = run_native(s, true);
  // healthy: straight off to the right, heading unchanged; stalled: the base turns
  EXPECT_NEAR(healthy.trace.back().heading_rad, 0.0, 1e-9);
  EXPECT_GT(std::abs(stalled.trace.back().heading_rad), 0.3);
  EXPECT_EQ(stalled.trace.back().faults, "motor[1].stall");
}

TEST(ShippedFaultScenarios, JammedArmStaysUprightAndTheBaseGetsClear) {
  const RunOutput r = run_native(shipped("jammed-arm"), true);
  for (const TraceRow& row : r.trace) {
    ASSERT_EQ(row.servo1_deg, 90.0);
    ASSERT_EQ(row.servo2_deg, 90.0);
  }
  EXPECT_GE(r.summary.arm_reactions, 1);
  EXPECT_GE(r.summary.base_moves, 1);
  EXPECT_EQ(r.summary.contacts, 0);
}

TEST(ShippedFaultScenarios, EveryFaultKeyIsInTheScenarioDocs) {
  std::ifstream in(test_support::source_dir() / "docs" / "scenarios.md");
  std::stringstream text;
  text << in.rdbuf();
  const Scenario s = with_faults(R"(  - {target: "sonar[1]", type: bias}
  - {target: "sonar[1]", type: intermittent, drop_prob: 0.1}
  - {target: "sonar[1]", type: ghost, range_m: 1, prob: 0.1}
  - {target: "sonar[1]", type: specular, prob: 0.1}
  - {target: "motor[1]", type: weak, factor: 0.1}
  - {target: "servo[1]", type: slow, deg_per_s: 10}
)");
  const YAML::Node node = scenario_to_yaml(s)["faults"];
  for (const auto& item : node) {
    for (const auto& kv : item) {
      EXPECT_THAT(text.str(), HasSubstr("`" + kv.first.Scalar() + "`"));
    }
  }
  for (const char* key : {"at_s", "for_ms", "delay_ms", "until_s"}) {
    EXPECT_THAT(text.str(), HasSubstr("`" + std::string(key) + "`"));
  }
}

}  // namespace
}  // namespace hribench::core
