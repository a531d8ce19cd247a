// mcu and serial faults with the firmware in the loop: a real reset of the simulated AVR,
// a real hang that the AVR watchdog ends, and a faulted serial line; and the referee:
// the same scenario natively gives the same actuator events (each within one servo
// frame), the same fault time and the same configuration.
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "hribench/core/mcu_fault.h"
#include "hribench/core/robot_params.h"
#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/fil/fil_runner.h"

namespace hribench::fil {
namespace {

namespace tm = controller::telemetry;

std::string command(const core::ActuatorEvent& e) {
  if (e.kind == core::ActuatorEvent::Kind::kArm) {
    return "arm " + std::to_string(e.arm.servo1_deg) + "/" + std::to_string(e.arm.servo2_deg);
  }
  return "base " + std::to_string(e.drive[0]) + "/" + std::to_string(e.drive[1]) + "/" +
         std::to_string(e.drive[2]);
}

// the shipped reset scenario with its faults replaced by `faults` (YAML flow list)
core::Scenario approach(const std::string& faults, controller::AlgorithmId algorithm) {
  const std::string file =
      std::string(HRIBENCH_SCENARIO_DIR) + "/faults/reset-during-approach.yaml";
  YAML::Node root = YAML::LoadFile(file);
  root["faults"] = YAML::Load(faults);
  core::Scenario s = core::parse_scenario(root, file);
  s.robot.algorithm = algorithm;
  return s;
}

// both ways, and the referee's checks
void referee(const core::Scenario& s, const core::RunOutput& native, const FilOutput& fil) {
  ASSERT_EQ(native.events.size(), fil.run.events.size());
  for (size_t i = 0; i < native.events.size(); ++i) {
    EXPECT_EQ(command(native.events[i]), command(fil.run.events[i])) << "event " << i;
    EXPECT_LE(std::abs(native.events[i].t_us - fil.run.events[i].t_us), 21000) << "event " << i;
  }
  EXPECT_EQ(native.summary.contacts, fil.run.summary.contacts);
  EXPECT_NEAR(native.summary.min_clearance_m, fil.run.summary.min_clearance_m, 0.02);
  ASSERT_EQ(native.fault_active_s.size(), s.faults.size());
  for (size_t i = 0; i < s.faults.size(); ++i) {
    EXPECT_NEAR(native.fault_active_s[i], fil.run.fault_active_s[i], 2e-3) << "fault " << i;
  }
  EXPECT_EQ(fil.stats.ping_mismatches, 0u);
}

const controller::AlgorithmId kAlgorithms[] = {controller::AlgorithmId::kArmFirst,
                                               controller::AlgorithmId::kBaseFirst};

TEST(FilMcuReset, ARealResetMidApproachStopsTheBaseAndTheAlgorithmRestarts) {
  for (const auto a : kAlgorithms) {
    SCOPED_TRACE(controller::algorithm_name(a));
    const core::Scenario s = approach("[{target: mcu, type: reset, at_s: 2.5}]", a);
    const core::RunOutput native = core::run_native(s, false);
    const FilOutput fil = run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = false});
    referee(s, native, fil);
    // one reset, reported as a brown-out by the rebooted firmware's Hello
    EXPECT_EQ(fil.stats.resets, 1u);
    ASSERT_EQ(fil.stats.reset_causes.size(), 2u);
    EXPECT_EQ(fil.stats.reset_causes[0], tm::kResetPowerOn);
    EXPECT_EQ(fil.stats.reset_causes[1], tm::kResetBrownOut);
    // the base's command is zero within 1 ms of the reset, and the reboot took the
    // start-up's time as the native model has it (about 7.1 ms for the paper's algorithms:
    // the Config and ConfigAck carry four parameter pairs each, and the ConfigAck leaves
    // before the run LED; core::BootTiming)
    bool stopped = false;
    for (const core::ActuatorEvent& e : fil.run.events) {
      if (e.t_us >= 2'500'000 && e.kind == core::ActuatorEvent::Kind::kBase) {
        EXPECT_LE(e.t_us, 2'501'000);
        EXPECT_EQ(command(e), "base 0/0/0");
        stopped = true;
        break;
      }
    }
    EXPECT_TRUE(stopped);
    EXPECT_NEAR(fil.run.fault_active_s[0], native.fault_active_s[0], 0.1e-3);
    EXPECT_TRUE(fil.stats.config_from_host);
  }
}

TEST(FilMcuReset, EveryAlgorithmRebootsInTheNativeModelsTimeWhateverItsParameterCount) {
  // core::BootTiming's start-up grows with the parameter pairs (Config in, ConfigAck out
  // before the run LED): 3 (potential-field) to 8 (ssm) pairs, each within 50 us
  for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
    const auto a = static_cast<controller::AlgorithmId>(i);
    SCOPED_TRACE(controller::algorithm_name(a));
    core::Scenario s =
        approach("[{target: mcu, type: reset, at_s: 2.5}]", controller::AlgorithmId::kArmFirst);
    core::switch_algorithm(s.robot, a);
    const core::RunOutput native = core::run_native(s, false);
    const FilOutput fil = run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = false});
    ASSERT_EQ(fil.run.fault_active_s.size(), 1u);
    EXPECT_NEAR(fil.run.fault_active_s[0], native.fault_active_s[0], 50e-6);
    EXPECT_EQ(fil.stats.dropped_frames, 0u);
  }
}

TEST(FilMcuStall, ATwoSecondHangEndsInAWatchdogResetAndAStoppedBase) {
  const core::Scenario s = approach("[{target: mcu, type: stall, at_s: 2.5, for_ms: 2000}]",
                                    controller::AlgorithmId::kArmFirst);
  const FilOutput fil = run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = false});
  EXPECT_EQ(fil.stats.resets, 1u);
  ASSERT_EQ(fil.stats.reset_causes.size(), 2u);
  EXPECT_EQ(fil.stats.reset_causes[1] & tm::kResetWatchdog, tm::kResetWatchdog);
  // the base drove on during the hang, then stopped within the watchdog period
  const core::ActuatorEvent* stop = nullptr;
  for (const core::ActuatorEvent& e : fil.run.events) {
    if (e.t_us >= 2'500'000) {
      stop = &e;
      break;
    }
  }
  ASSERT_NE(stop, nullptr);
  EXPECT_EQ(command(*stop), "base 0/0/0");
  EXPECT_LE(stop->t_us, 2'500'000 + core::kWatchdogTimeoutUs + 2000);
  EXPECT_GE(stop->t_us, 2'500'000 + core::kWatchdogTimeoutUs - 2000);
  // and natively the same
  referee(s, core::run_native(s, false), fil);
}

TEST(FilSerialFaults, ALostConfigLeavesTheFirmwareOnItsDefaults) {
  // base-first asked for over a line that loses every byte: arm-first, the default, runs
  const core::Scenario s =
      approach("[{target: serial, type: loss, prob: 1}]", controller::AlgorithmId::kBaseFirst);
  const FilOutput fil = run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = false});
  EXPECT_FALSE(fil.stats.config_from_host);
  EXPECT_EQ(fil.stats.config, tm::default_config());
  EXPECT_EQ(fil.stats.host_frames, 0u);
  // the bench's own tap still saw every frame
  EXPECT_GT(fil.stats.frames, 100u);
  referee(s, core::run_native(s, false), fil);
}

TEST(FilSerialFaults, ResetsOverALossyDelayedLineAgreeWithTheNativeModel) {
  for (const char* faults :
       {"[{target: serial, type: loss, prob: 0.02}, {target: mcu, type: reset, at_s: 2.5}, "
        "{target: mcu, type: reset, at_s: 4}]",
        "[{target: serial, type: delay, delay_ms: 100}, {target: mcu, type: reset, at_s: 2.5}]",
        "[{target: serial, type: delay, delay_ms: 600}, {target: mcu, type: reset, at_s: 2.5}]"}) {
    SCOPED_TRACE(faults);
    const core::Scenario s = approach(faults, controller::AlgorithmId::kBaseFirst);
    const FilOutput fil = run_fil(s, HRIBENCH_FIRMWARE_ELF, {.trace = false});
    referee(s, core::run_native(s, false), fil);
  }
}

}  // namespace
}  // namespace hribench::fil
