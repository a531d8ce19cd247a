// Firmware-in-the-loop runs of the real firmware ELF with outcomes a person can check: the
// pin map (every sensor, every motor direction, both servos), the start-up configuration
// over serial and its documented default, bad firmware files, determinism.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "hribench/controller/algorithms.h"
#include "hribench/controller/paper_algorithms.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/core/world_driver.h"
#include "hribench/fil/fil_runner.h"

namespace hribench::fil {
namespace {

namespace ctl = controller;
using core::ActuatorEvent;

constexpr double kDeg = std::numbers::pi / 180.0;
const std::string kElf = HRIBENCH_FIRMWARE_ELF;
// ids of the paper algorithms' parameters in a Config
constexpr uint8_t kSafeDistance = static_cast<uint8_t>(ctl::PaperParam::kSafeDistanceMm);
constexpr uint8_t kArmHold = static_cast<uint8_t>(ctl::PaperParam::kArmHoldMs);
constexpr uint8_t kBaseHold = static_cast<uint8_t>(ctl::PaperParam::kBaseHoldMs);
constexpr uint8_t kArmMapping = static_cast<uint8_t>(ctl::PaperParam::kArmMapping);

// A robot at the origin and one person standing `clearance_m` from the rim straight in
// front of sensor k (0-based), so only sensor k sees anyone.
core::Scenario person_at_sensor(int k, double clearance_m, ctl::AlgorithmId algorithm,
                                double duration_s) {
  core::Scenario s;
  s.name = "fil-test";
  s.duration_s = duration_s;
  s.robot.algorithm = algorithm;
  sim::HumanSpec h;
  h.start = (0.25 + clearance_m + h.radius_m) * sim::unit(ctl::kSensorBearingDeg[k] * kDeg);
  s.humans.push_back(h);
  return s;
}

// the first event of `kind` that is not the start-up command (upright arm, wheels stopped)
const core::ActuatorEvent* first_reaction(const core::RunOutput& r,
                                          core::ActuatorEvent::Kind kind) {
  for (const core::ActuatorEvent& e : r.events) {
    if (e.kind != kind) continue;
    if (kind == core::ActuatorEvent::Kind::kArm && e.arm.servo1_deg == 90 && e.arm.servo2_deg == 90)
      continue;
    if (kind == core::ActuatorEvent::Kind::kBase && e.drive[0] == 0 && e.drive[1] == 0 &&
        e.drive[2] == 0)
      continue;
    return &e;
  }
  return nullptr;
}

TEST(FilRunner, EachSensorsEchoReachesTheFirmwareAndTheArmTiltsAwayFromIt) {
  // arm-first: the first answer to a person at sensor k is the geometric pose for k, read
  // back from the servo pulses. Checks all six trigger/echo pairs and both servo outputs
  for (int k = 0; k < ctl::kNumSensors; ++k) {
    const auto out =
        run_fil(person_at_sensor(k, 0.3, ctl::AlgorithmId::kArmFirst, 0.6), kElf, {.trace = false});
    const core::ActuatorEvent* arm = first_reaction(out.run, core::ActuatorEvent::Kind::kArm);
    ASSERT_NE(arm, nullptr) << "sensor " << k + 1;
    EXPECT_EQ(arm->arm.servo1_deg, ctl::kArmGeometric[k].servo1_deg) << "sensor " << k + 1;
    EXPECT_EQ(arm->arm.servo2_deg, ctl::kArmGeometric[k].servo2_deg) << "sensor " << k + 1;
    EXPECT_EQ(out.stats.ping_mismatches, 0u);
    EXPECT_EQ(out.stats.bad_triggers, 0u);
    EXPECT_EQ(out.stats.bad_servo_pulses, 0u);
  }
}

TEST(FilRunner, EachSensorDrivesTheBaseAwayThroughTheL293dInputs) {
  // base-first: the first answer is the Table I primitive away from sensor k, read back from
  // the direction and enable pins: all six primitives, every motor in both senses
  for (int k = 0; k < ctl::kNumSensors; ++k) {
    const auto out = run_fil(person_at_sensor(k, 0.3, ctl::AlgorithmId::kBaseFirst, 0.3), kElf,
                             {.trace = false});
    const core::ActuatorEvent* base = first_reaction(out.run, core::ActuatorEvent::Kind::kBase);
    ASSERT_NE(base, nullptr) << "sensor " << k + 1;
    int8_t want[ctl::kNumWheels];
    ctl::primitive_drive(ctl::kAwayFromSensor[k], want);
    for (int i = 0; i < ctl::kNumWheels; ++i) {
      EXPECT_EQ(base->drive[i], want[i]) << "sensor " << k + 1 << " wheel " << i + 1;
    }
    EXPECT_EQ(first_reaction(out.run, core::ActuatorEvent::Kind::kArm), nullptr);
  }
}

TEST(FilRunner, TheScenariosConfigurationTravelsOverSerial) {
  core::Scenario s = person_at_sensor(1, 0.3, ctl::AlgorithmId::kBaseFirst, 1.0);
  s.robot.params["arm_hold_ms"] = 350;
  s.robot.params["base_hold_ms"] = 250;
  const auto out = run_fil(s, kElf, {.trace = false});
  EXPECT_TRUE(out.stats.config_acked);
  EXPECT_TRUE(out.stats.config_from_host);
  EXPECT_EQ(out.stats.config.algorithm, ctl::AlgorithmId::kBaseFirst);
  EXPECT_EQ(out.stats.config.params.value[kArmHold], 350);
  EXPECT_EQ(out.stats.config.params.value[kBaseHold], 250);
  // the config exchange is quick: Hello, Config and ConfigAck are a few bytes at 115200 Bd
  EXPECT_LT(out.stats.boot_s, 0.01);

  // a person at 30 cm with a 25 cm safe distance is no intrusion: nothing moves
  s.robot.params["safe_distance_mm"] = 250;
  const auto calm = run_fil(s, kElf, {.trace = false});
  EXPECT_EQ(calm.stats.config.params.value[kSafeDistance], 250);
  EXPECT_EQ(calm.run.summary.arm_reactions, 0);
  EXPECT_EQ(calm.run.summary.base_moves, 0);
}

TEST(FilRunner, WithoutAConfigurationTheFirmwareRunsItsDefaultsAfterTheTimeout) {
  // the scenario asks for base-first, but nobody tells the firmware: after 1 s it runs its
  // documented default, arm-first with 50 cm, so the arm answers first
  const core::Scenario s = person_at_sensor(0, 0.3, ctl::AlgorithmId::kBaseFirst, 0.6);
  const auto out = run_fil(s, kElf, {.trace = false, .send_config = false});
  EXPECT_FALSE(out.stats.config_from_host);
  EXPECT_EQ(out.stats.config.algorithm, ctl::AlgorithmId::kArmFirst);
  EXPECT_EQ(out.stats.config.params.value[kSafeDistance], 500);
  EXPECT_EQ(out.stats.config.params.value[kArmHold], 200);
  EXPECT_EQ(out.stats.config.params.value[kBaseHold], 500);
  EXPECT_EQ(out.stats.config.params.value[kArmMapping], 0);  // geometric
  EXPECT_GE(out.stats.boot_s, ctl::telemetry::kConfigTimeoutMs / 1000.0);
  EXPECT_NE(first_reaction(out.run, core::ActuatorEvent::Kind::kArm), nullptr);
}

// The firmware times an echo by its two edge interrupts. While it waited for the edges with
// interrupts off between wake-ups (its clock read and timeout checks), an edge could wait
// several us for them and paper-s1's echoes came up to 15 us (2.6 mm) off the model: 14 of
// 209 under the three threshold algorithms more than 4 us off, against 5 of 209 once the
// waiting loop keeps interrupts on (the rest are edges behind Timer0's tick or the UART's
// transmit interrupt). A reading that close to a threshold then tipped natively and in FIL
// differently (the fault referee's motor_weak case under arm-first, docs/fil.md).
TEST(FilRunner, TheFirmwareTimesEchoesWithinAFewMicrosecondsOfTheModel) {
  const std::string file = std::string(HRIBENCH_SCENARIO_DIR) + "/paper-s1.yaml";
  uint32_t echoes = 0, off = 0;
  for (uint8_t a = 0; a < ctl::kNumAlgorithms; ++a) {
    const auto id = static_cast<ctl::AlgorithmId>(a);
    if (ctl::algorithm_continuous(id)) continue;
    core::Scenario s = core::load_scenario_file(file);
    s.robot.algorithm = id;
    const FilOutput out = run_fil(s, kElf, {.trace = false});
    EXPECT_EQ(out.stats.ping_mismatches, 0u);
    echoes += out.stats.echoes;
    off += out.stats.echoes_off;
  }
  ASSERT_GE(echoes, 150u);
  // at most 3 in 100 (the waiting loop with interrupts off had 6.7 in 100)
  EXPECT_LE(off * 100, echoes * 3) << off << " of " << echoes << " echoes more than 4 us off";
}

TEST(FilRunner, TheSameRunGivesTheSameBytes) {
  const core::Scenario s = person_at_sensor(2, 0.2, ctl::AlgorithmId::kArmFirst, 2.0);
  const auto a = run_fil(s, kElf), b = run_fil(s, kElf);
  EXPECT_FALSE(a.run.trace.empty());
  EXPECT_EQ(core::trace_csv(a.run.trace, a.run.num_humans),
            core::trace_csv(b.run.trace, b.run.num_humans));
  EXPECT_EQ(a.stats.cycles, b.stats.cycles);
}

TEST(FilRunner, AMissingFirmwareFileIsAClearError) {
  const core::Scenario s = person_at_sensor(0, 1.0, ctl::AlgorithmId::kArmFirst, 0.1);
  try {
    run_fil(s, "no-such-firmware.elf");
    FAIL() << "no error";
  } catch (const FilError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-firmware.elf"), std::string::npos);
  }
}

TEST(FilRunner, AFileThatIsNotAnElfIsAClearError) {
  const auto path = std::filesystem::temp_directory_path() / "hribench-not-an-elf.txt";
  std::ofstream(path) << "this is not firmware\n";
  const core::Scenario s = person_at_sensor(0, 1.0, ctl::AlgorithmId::kArmFirst, 0.1);
  EXPECT_THROW(run_fil(s, path.string()), FilError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hribench::fil
