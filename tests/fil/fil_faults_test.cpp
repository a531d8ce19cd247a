// The referee on faulted runs: for every sonar, motor and servo fault type, the same
// scenario natively and with the firmware in the loop gives the same actuator events (each
// within one servo frame), the same missed pings and the same fault time. Both sides ask
// the one fault layer (core/faults.h), so a difference would be a timing or wiring bug.
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/fil/fil_runner.h"
#include "referee_tolerance.h"

namespace hribench::fil {
namespace {

struct FaultCase {
  const char* name;      // the test's name
  const char* scenario;  // a shipped scenario
  const char* fault;     // one faults: item, YAML flow map
};

void PrintTo(const FaultCase& c, std::ostream* os) {
  *os << c.name;
}

const FaultCase kCases[] = {
    {"sonar_off", "standing-person", R"({target: "sonar[2]", type: off})"},
    {"sonar_stuck", "paper-s1", R"({target: "sonar[*]", type: stuck, from_s: 10.5, until_s: 14})"},
    {"sonar_max_range", "paper-s2", R"({target: "sonar[1]", type: max-range, from_s: 3})"},
    {"sonar_bias", "standing-person",
     R"({target: "sonar[2]", type: bias, scale: 0.5, offset_m: 0.1})"},
    {"sonar_intermittent", "paper-s1",
     R"({target: "sonar[*]", type: intermittent, drop_prob: 0.3})"},
    {"sonar_ghost", "from-behind", R"({target: "sonar[3]", type: ghost, range_m: 0.3, prob: 0.2})"},
    {"sonar_crosstalk", "paper-s1", R"({target: "sonar[*]", type: crosstalk, prob: 0.05})"},
    {"sonar_specular", "from-behind",
     R"({target: "sonar[*]", type: specular, prob: 1, grazing_deg: 10})"},
    {"motor_off", "standing-person", R"({target: "motor[1]", type: off})"},
    {"motor_stall", "standing-person", R"({target: "motor[2]", type: stall})"},
    {"motor_weak", "paper-s1", R"({target: "motor[2]", type: weak, factor: 0.3})"},
    {"motor_reversed", "paper-s1", R"({target: "motor[2]", type: reversed, from_s: 4})"},
    {"servo_jam", "paper-s2", R"({target: "servo[1]", type: jam, from_s: 2})"},
    {"servo_slow", "paper-s1", R"({target: "servo[2]", type: slow, deg_per_s: 40})"},
};

std::string case_name(const testing::TestParamInfo<FaultCase>& info) {
  return info.param.name;
}

// "arm 117/52" or "base 0/100/-100"
std::string command(const core::ActuatorEvent& e) {
  if (e.kind == core::ActuatorEvent::Kind::kArm) {
    return "arm " + std::to_string(e.arm.servo1_deg) + "/" + std::to_string(e.arm.servo2_deg);
  }
  return "base " + std::to_string(e.drive[0]) + "/" + std::to_string(e.drive[1]) + "/" +
         std::to_string(e.drive[2]);
}

core::Scenario faulted(const FaultCase& c) {
  const std::string file = std::string(HRIBENCH_SCENARIO_DIR) + "/" + c.scenario + ".yaml";
  YAML::Node root = YAML::LoadFile(file);
  root["faults"].push_back(YAML::Load(c.fault));
  return core::parse_scenario(root, file);
}

class FaultReferee : public testing::TestWithParam<FaultCase> {};

TEST_P(FaultReferee, NativeAndFirmwareInTheLoopAgree) {
  for (uint8_t a = 0; a < controller::kNumAlgorithms; ++a) {
    const auto id = static_cast<controller::AlgorithmId>(a);
    // the exact comparison below is for the threshold algorithms (referee_tolerance.h)
    if (controller::algorithm_continuous(id)) continue;
    core::Scenario s = faulted(GetParam());
    s.robot.algorithm = id;
    SCOPED_TRACE(controller::algorithm_name(s.robot.algorithm));
    const core::RunOutput native = core::run_native(s, false);
    const FilOutput fil = run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = false});
    const core::Summary &n = native.summary, &f = fil.run.summary;
    ASSERT_EQ(native.events.size(), fil.run.events.size());
    for (size_t i = 0; i < native.events.size(); ++i) {
      EXPECT_EQ(command(native.events[i]), command(fil.run.events[i])) << "event " << i;
      EXPECT_LE(std::abs(native.events[i].t_us - fil.run.events[i].t_us), 21000) << "event " << i;
    }
    EXPECT_EQ(n.missed_pings, f.missed_pings);
    EXPECT_LE(std::abs(n.pings - f.pings), 1);
    EXPECT_EQ(n.contacts, f.contacts);
    EXPECT_NEAR(n.min_clearance_m, f.min_clearance_m, 0.02);
    EXPECT_NEAR(n.base_travel_m, f.base_travel_m, 0.02);
    EXPECT_NEAR(n.min_arm_clearance_m, f.min_arm_clearance_m, 0.02);
    ASSERT_EQ(native.fault_active_s.size(), 1u);
    EXPECT_NEAR(native.fault_active_s[0], fil.run.fault_active_s[0], 1e-3);
    // the firmware measured the faulted echoes the model gave it
    EXPECT_EQ(fil.stats.ping_mismatches, 0u);
    EXPECT_EQ(fil.stats.bad_triggers, 0u);

    // and the fault did something: the healthy run differs in its events, its missed
    // pings or where the base and the arm went
    core::Scenario healthy_scenario = s;
    healthy_scenario.faults.clear();
    const core::RunOutput healthy = core::run_native(healthy_scenario, true);
    const core::RunOutput traced = core::run_native(s, true);
    bool same_events = healthy.events.size() == native.events.size();
    for (size_t i = 0; same_events && i < native.events.size(); ++i) {
      same_events = command(healthy.events[i]) == command(native.events[i]) &&
                    healthy.events[i].t_us == native.events[i].t_us;
    }
    bool same_world = healthy.trace.size() == traced.trace.size();
    for (size_t i = 0; same_world && i < traced.trace.size(); ++i) {
      const core::TraceRow &a = healthy.trace[i], &b = traced.trace[i];
      same_world = a.position_m == b.position_m && a.heading_rad == b.heading_rad &&
                   a.servo1_deg == b.servo1_deg && a.servo2_deg == b.servo2_deg &&
                   a.reading_m == b.reading_m;
    }
    const bool differs =
        !same_events || healthy.summary.missed_pings != n.missed_pings || !same_world;
    EXPECT_TRUE(differs) << "the fault changed nothing";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryFaultType, FaultReferee, testing::ValuesIn(kCases), case_name);

}  // namespace
}  // namespace hribench::fil
