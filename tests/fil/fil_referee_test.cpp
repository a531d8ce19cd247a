// The referee: every built-in scenario (and one with a reactive person) under every algorithm, run
// natively and with the firmware in the loop, must agree (issue 4): the same actuator events in the
// same order, minimum clearance within 2 cm, mean reaction latency within 50 ms, equal contact
// counts; a continuous algorithm's drives within the step of referee_tolerance.h. The native timing
// model is calibrated on the firmware (docs/timing.md), so the test also holds each event to one
// servo frame of its firmware time and the loop period to 0.1%.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/fil/fil_runner.h"
#include "hribench/io/files.h"
#include "referee_tolerance.h"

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

// the drive commanded at `t_us` by the last base event at or before it
std::array<int, controller::kNumWheels> drive_at(const std::vector<core::ActuatorEvent>& events,
                                                 int64_t t_us) {
  std::array<int, controller::kNumWheels> d{};
  for (const core::ActuatorEvent& e : events) {
    if (e.t_us > t_us) break;
    if (e.kind != core::ActuatorEvent::Kind::kBase) continue;
    for (int w = 0; w < controller::kNumWheels; ++w) d[w] = e.drive[w];
  }
  return d;
}

// a continuous algorithm: drives within the step on all but a small share of samples, and
// the same arm poses away from upright (referee_tolerance.h)
void expect_continuous_agreement(const std::vector<core::ActuatorEvent>& native,
                                 const std::vector<core::ActuatorEvent>& fil, double duration_s,
                                 const RefereeTolerance& tol) {
  int samples = 0, off = 0, worst = 0;
  for (int64_t t = 0; t <= static_cast<int64_t>(duration_s * 1e6); t += kDriveSampleUs) {
    const auto a = drive_at(native, t), b = drive_at(fil, t);
    int diff = 0;
    for (int w = 0; w < controller::kNumWheels; ++w) diff = std::max(diff, std::abs(a[w] - b[w]));
    ++samples;
    if (diff > tol.drive_step) ++off;
    worst = std::max(worst, diff);
  }
  EXPECT_LE(off, kMaxOffStepShare * samples)
      << off << " of " << samples << " drive samples differ by more than " << tol.drive_step
      << " (largest " << worst << ")";
  std::set<std::string> poses_native, poses_fil;
  for (const auto& e : native) {
    if (e.kind == core::ActuatorEvent::Kind::kArm) poses_native.insert(command(e));
  }
  for (const auto& e : fil) {
    if (e.kind == core::ActuatorEvent::Kind::kArm) poses_fil.insert(command(e));
  }
  EXPECT_EQ(poses_native, poses_fil);
}

// runs `s` both ways and applies every check of the referee
void referee(const core::Scenario& s) {
  const core::RunOutput native = core::run_native(s, false);
  const FilOutput fil = run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = false});
  const core::Summary &n = native.summary, &f = fil.run.summary;

  // the four requirements; a continuous algorithm's drives within a step
  // (referee_tolerance.h)
  const RefereeTolerance tol = referee_tolerance(s.robot.algorithm);
  if (tol.continuous) {
    expect_continuous_agreement(native.events, fil.run.events, s.duration_s, tol);
  } else {
    ASSERT_EQ(native.events.size(), fil.run.events.size());
    for (size_t i = 0; i < native.events.size(); ++i) {
      EXPECT_EQ(command(native.events[i]), command(fil.run.events[i])) << "event " << i;
    }
  }
  EXPECT_NEAR(n.min_clearance_m, f.min_clearance_m, tol.clearance_m);
  ASSERT_EQ(n.reaction_latency_s.has_value(), f.reaction_latency_s.has_value());
  if (n.reaction_latency_s) {
    EXPECT_NEAR(*n.reaction_latency_s, *f.reaction_latency_s, 0.05);
  }
  EXPECT_EQ(n.contacts, f.contacts);

  // what the calibrated timing model gives beyond them: an event moves at most one servo
  // frame (a pose set near the firmware's write point may ride the next frame), the loop
  // period agrees within 0.1%, and so does the number of pings
  if (!tol.continuous) {
    for (size_t i = 0; i < native.events.size(); ++i) {
      EXPECT_LE(std::abs(native.events[i].t_us - fil.run.events[i].t_us), 21000) << "event " << i;
    }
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

// switches `s` to `algorithm`, dropping the parameters it does not declare (the paper
// scenarios set robot.safe_distance_m, which ssm has no use for)
void use_algorithm(core::Scenario& s, controller::AlgorithmId algorithm) {
  s.robot.algorithm = algorithm;
  const controller::ParamTable table = controller::algorithm_params(algorithm);
  const controller::ParamText* text = controller::algorithm_param_text(algorithm);
  for (auto it = s.robot.params.begin(); it != s.robot.params.end();) {
    if (controller::find_param(text, table.count, it->first.c_str()) < 0) {
      it = s.robot.params.erase(it);
    } else {
      ++it;
    }
  }
}

TEST_P(Referee, NativeAndFirmwareInTheLoopAgree) {
  const std::string stem = std::filesystem::path(GetParam().file).stem().string();
  if (const char* why = known_disagreement(GetParam().algorithm, false, stem)) {
    GTEST_SKIP() << why;
  }
  core::Scenario s = core::load_scenario_file(GetParam().file);
  use_algorithm(s, GetParam().algorithm);
  referee(s);
}

TEST(RefereeWithImperfectSensors, NoiseAndDropoutDrawTheSameNumbersInBoth) {
  // the run's random stream is drawn three times per ping, in ping order: with the same
  // pings, native and firmware runs see the same noisy and dropped readings
  for (uint8_t a = 0; a < controller::kNumAlgorithms; ++a) {
    const auto id = static_cast<controller::AlgorithmId>(a);
    if (const char* why = known_disagreement(id, true, "paper-s1")) {
      std::printf("skipped %s: %s\n", controller::algorithm_name(id), why);
      continue;
    }
    core::Scenario s = core::load_scenario_file(HRIBENCH_SCENARIO_DIR "/paper-s1.yaml");
    use_algorithm(s, id);
    s.sensors.noise_sd_m = 0.01;
    s.sensors.dropout_prob = 0.1;
    SCOPED_TRACE(controller::algorithm_name(s.robot.algorithm));
    referee(s);
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltInScenarios, Referee, testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace hribench::fil
