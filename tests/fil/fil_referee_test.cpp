// The referee: every built-in scenario (and one with a reactive person) under both algorithms, run
// natively and with the firmware in the loop, must agree (issue 4): the same actuator events in the
// same order, minimum clearance within 2 cm, mean reaction latency within 50 ms, equal contact
// counts. The native timing model is calibrated on the firmware (docs/timing.md), so the test also
// holds each event to one servo frame of its firmware time and the loop period to 0.1%.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/fil/fil_runner.h"
#include "hribench/io/files.h"

namespace hribench::fil {
namespace {

struct Case {
  std::string file;
  controller::AlgorithmId algorithm;
};

// how gtest names a case in its output
void PrintTo(const Case& c, std::ostream* os) {
  *os << std::filesystem::path(c.file).filename().string() << " "
      << controller::algorithm_name(c.algorithm);
}

std::vector<Case> all_cases() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(HRIBENCH_SCENARIO_DIR)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  // and one with a reactive person: a social-force walker that the robot answers
  files.push_back(
      (std::filesystem::path(HRIBENCH_SCENARIO_DIR) / "people/social-force-pass.yaml").string());
  std::vector<Case> cases;
  for (const auto& f : files) {
    for (uint8_t a = 0; a < controller::kNumAlgorithms; ++a) {
      cases.push_back({f, static_cast<controller::AlgorithmId>(a)});
    }
  }
  return cases;
}

std::string case_name(const testing::TestParamInfo<Case>& info) {
  std::string name = std::filesystem::path(info.param.file).stem().string() + "_" +
                     controller::algorithm_name(info.param.algorithm);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

// "arm 117/52" or "base 0/100/-100": what an event commands, without its time
std::string command(const core::ActuatorEvent& e) {
  if (e.kind == core::ActuatorEvent::Kind::kArm) {
    return "arm " + std::to_string(e.arm.servo1_deg) + "/" + std::to_string(e.arm.servo2_deg);
  }
  return "base " + std::to_string(e.drive[0]) + "/" + std::to_string(e.drive[1]) + "/" +
         std::to_string(e.drive[2]);
}

// runs `s` both ways and applies every check of the referee
void referee(const core::Scenario& s) {
  const core::RunOutput native = core::run_native(s, false);
  const FilOutput fil = run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = false});
  const core::Summary &n = native.summary, &f = fil.run.summary;

  // the four requirements
  ASSERT_EQ(native.events.size(), fil.run.events.size());
  for (size_t i = 0; i < native.events.size(); ++i) {
    EXPECT_EQ(command(native.events[i]), command(fil.run.events[i])) << "event " << i;
  }
  EXPECT_NEAR(n.min_clearance_m, f.min_clearance_m, 0.02);
  ASSERT_EQ(n.reaction_latency_s.has_value(), f.reaction_latency_s.has_value());
  if (n.reaction_latency_s) {
    EXPECT_NEAR(*n.reaction_latency_s, *f.reaction_latency_s, 0.05);
  }
  EXPECT_EQ(n.contacts, f.contacts);

  // what the calibrated timing model gives beyond them: an event moves at most one servo
  // frame (a pose set near the firmware's write point may ride the next frame), the loop
  // period agrees within 0.1%, and so does the number of pings
  for (size_t i = 0; i < native.events.size(); ++i) {
    EXPECT_LE(std::abs(native.events[i].t_us - fil.run.events[i].t_us), 21000) << "event " << i;
  }
  EXPECT_NEAR(n.mean_loop_s, f.mean_loop_s, 1e-3 * n.mean_loop_s);
  EXPECT_LE(std::abs(n.pings - f.pings), 1);

  // the harness saw a healthy firmware
  EXPECT_TRUE(fil.stats.config_acked);
  EXPECT_EQ(fil.stats.rejected_frames, 0u);
  EXPECT_EQ(fil.stats.dropped_frames, 0u);
  EXPECT_EQ(fil.stats.ping_mismatches, 0u);
  EXPECT_EQ(fil.stats.bad_triggers, 0u);
  EXPECT_EQ(fil.stats.bad_servo_pulses, 0u);
  EXPECT_EQ(static_cast<int>(fil.stats.pings), f.pings);
}

class Referee : public testing::TestWithParam<Case> {};

TEST_P(Referee, NativeAndFirmwareInTheLoopAgree) {
  core::Scenario s = core::load_scenario_file(GetParam().file);
  s.robot.algorithm = GetParam().algorithm;
  referee(s);
}

TEST(RefereeWithImperfectSensors, NoiseAndDropoutDrawTheSameNumbersInBoth) {
  // the run's random stream is drawn three times per ping, in ping order: with the same
  // pings, native and firmware runs see the same noisy and dropped readings
  for (uint8_t a = 0; a < controller::kNumAlgorithms; ++a) {
    core::Scenario s = core::load_scenario_file(HRIBENCH_SCENARIO_DIR "/paper-s1.yaml");
    s.robot.algorithm = static_cast<controller::AlgorithmId>(a);
    s.sensors.noise_sd_m = 0.01;
    s.sensors.dropout_prob = 0.1;
    SCOPED_TRACE(controller::algorithm_name(s.robot.algorithm));
    referee(s);
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltInScenarios, Referee, testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace hribench::fil
