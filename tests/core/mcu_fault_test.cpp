// The native model of mcu resets and stalls and of the serial line's faults (core/
// mcu_fault.h, core/serial_fault.h): runs whose timing a person can work out from the
// watchdog period, the firmware's start-up and the config window.
#include "hribench/core/mcu_fault.h"

#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "test_support.h"

namespace hribench::core {
namespace {

Scenario shipped(const char* name) {
  return load_scenario_file(
      (test_support::source_dir() / "scenarios" / "faults" / (std::string(name) + ".yaml"))
          .string());
}

bool stopped(const ActuatorEvent& e) {
  return e.kind == ActuatorEvent::Kind::kBase && e.drive[0] == 0 && e.drive[1] == 0 &&
         e.drive[2] == 0;
}

/// The serial line losing each byte with probability `prob`, over the whole run.
FaultSpec serial_loss(double prob) {
  FaultSpec f;
  f.target = FaultTarget::kSerial;
  f.type = FaultType::kLoss;
  f.prob = prob;
  return f;
}

/// The serial line delaying each byte by `delay_ms` each way, over the whole run.
FaultSpec serial_delay(double delay_ms) {
  FaultSpec f;
  f.target = FaultTarget::kSerial;
  f.type = FaultType::kDelay;
  f.delay_ms = delay_ms;
  return f;
}

// the start-up with a host that answers at once (the paper's algorithms: four parameters),
// and without a Config
const int64_t kAckUs =
    kBootTiming.ack_us(4, config_ack_frame_bytes(controller::telemetry::default_config()));
const int64_t kBootUs =
    kBootTiming.to_window_us +
    kBootTiming.config_us(hello_frame_bytes(),
                          config_frame_bytes(controller::telemetry::default_config())) +
    kAckUs;
const int64_t kBootNoConfigUs =
    kBootTiming.to_window_us + kBootTiming.window_us + kBootTiming.window_late_us + kAckUs;

TEST(BootTiming, TheStartUpExchangeTakesTheWireTimeOfItsFrames) {
  // 10 bits a byte at 115200 baud
  EXPECT_EQ(kBootTiming.byte_ns, 86805);
  // the paper's algorithms: a 9-byte Hello and a 26-byte Config (four parameter pairs of 5
  // bytes), 35 bytes or 3038 us, then 606 us of decoding; 4539 us from reset to run LED,
  // as measured in firmware-in-the-loop (docs/timing.md)
  EXPECT_EQ(hello_frame_bytes(), 9);
  EXPECT_EQ(config_frame_bytes(controller::telemetry::default_config()), 26);
  EXPECT_EQ(kBootTiming.config_us(9, 26), 3644);
  // then the ConfigAck (27 bytes) drains before the run LED: 2343 us on the wire, 132 us
  // plus 205 us for each of the four pairs besides; 7136 us from reset to run LED (FIL:
  // 7135)
  EXPECT_EQ(config_ack_frame_bytes(controller::telemetry::default_config()), 27);
  EXPECT_EQ(kAckUs, 132 + 4 * 205 + 2343);
  EXPECT_EQ(kBootUs, 7136);
  // an algorithm of two parameters sends a Config of 16 bytes: 10 bytes, 868 us, less
  EXPECT_EQ(kBootTiming.config_us(9, 16), 3644 - 868);
  // and one of six a Config of 36 bytes: 868 us more
  EXPECT_EQ(kBootTiming.config_us(9, 36), 3644 + 868);
}

TEST(McuReset, MidApproachTheBaseStopsAtTheResetAndTheAlgorithmRestartsAfterTheStartUp) {
  for (const auto algorithm :
       {controller::AlgorithmId::kArmFirst, controller::AlgorithmId::kBaseFirst}) {
    SCOPED_TRACE(controller::algorithm_name(algorithm));
    Scenario s = shipped("reset-during-approach");
    s.robot.algorithm = algorithm;
    const RunOutput out = run_native(s, true);
    constexpr int64_t kResetUs = 2'500'000;
    // the base is driving when the reset comes (the scenario is made so)...
    const TraceRow* before = nullptr;
    for (const TraceRow& r : out.trace) {
      if (r.t_us < kResetUs) before = &r;
    }
    ASSERT_NE(before, nullptr);
    EXPECT_TRUE(before->drive[0] != 0 || before->drive[1] != 0 || before->drive[2] != 0);
    // ...and its command drops to zero at the reset itself
    const ActuatorEvent* stop = nullptr;
    const ActuatorEvent* next_move = nullptr;
    for (const ActuatorEvent& e : out.events) {
      if (e.t_us >= kResetUs && stop == nullptr) {
        stop = &e;
      } else if (stop != nullptr && !stopped(e) && next_move == nullptr) {
        next_move = &e;
      }
    }
    ASSERT_NE(stop, nullptr);
    EXPECT_TRUE(stopped(*stop));
    EXPECT_EQ(stop->t_us, kResetUs);
    // the first answer after it comes after the start-up (Hello, Config, begin, a ping)
    ASSERT_NE(next_move, nullptr);
    EXPECT_GE(next_move->t_us, kResetUs + kBootUs);
    // the base is at rest 0.3 s on (79 ms spin-down), and the reset was in force for the
    // start-up's time
    for (const TraceRow& r : out.trace) {
      if (r.t_us >= kResetUs && r.t_us < kResetUs + kBootUs && r.t_us % 10000 == 0) {
        EXPECT_EQ(r.faults, "mcu.reset") << r.t_us;
      }
    }
    ASSERT_EQ(out.fault_active_s.size(), 1u);
    EXPECT_NEAR(out.fault_active_s[0], kBootUs * 1e-6, 1e-6);
  }
}

TEST(McuStall, TheBaseDrivesOnUntilTheWatchdogThenStops) {
  Scenario s = shipped("reset-during-approach");
  s.faults[0].type = FaultType::kStall;
  s.faults[0].for_ms = 2000;
  const RunOutput out = run_native(s, true);
  constexpr int64_t kStallUs = 2'500'000;
  const ActuatorEvent* stop = nullptr;
  for (const ActuatorEvent& e : out.events) {
    if (e.t_us >= kStallUs) {
      stop = &e;
      break;
    }
  }
  // nothing changes during the hang; the watchdog's reset stops the base 256 ms on
  ASSERT_NE(stop, nullptr);
  EXPECT_TRUE(stopped(*stop));
  EXPECT_EQ(stop->t_us, kStallUs + kWatchdogTimeoutUs);
  // the stall counts until the run LED after the watchdog's reboot
  EXPECT_NEAR(out.fault_active_s[0], (kWatchdogTimeoutUs + kBootUs) * 1e-6, 1e-6);
}

TEST(McuStall, AShortHangDelaysTheLoopWithoutAReset) {
  Scenario s = shipped("reset-during-approach");
  s.faults[0].type = FaultType::kStall;
  s.faults[0].for_ms = 100;
  const RunOutput out = run_native(s, false);
  for (const ActuatorEvent& e : out.events) {
    // no reset: the base is never stopped in the hang's aftermath by a reboot
    if (e.t_us >= 2'500'000 && e.t_us < 2'600'000) {
      EXPECT_FALSE(stopped(e));
    }
  }
  EXPECT_NEAR(out.fault_active_s[0], 0.1, 1e-6);
}

TEST(SerialFaults, ARobotThatNeverGotItsConfigRunsTheDefaults) {
  // base-first asked for; with every byte lost the firmware runs its default, arm-first,
  // whose first answer to the person is the arm
  Scenario s = shipped("reset-during-approach");
  s.faults.clear();
  s.robot.algorithm = controller::AlgorithmId::kBaseFirst;
  const RunOutput asked = run_native(s, false);
  s.faults = {serial_loss(1.0)};
  const RunOutput lost = run_native(s, false);
  Scenario defaults = s;
  defaults.faults.clear();
  defaults.robot.algorithm = controller::AlgorithmId::kArmFirst;
  const RunOutput arm_first = run_native(defaults, false);
  ASSERT_FALSE(asked.events.empty());
  EXPECT_EQ(asked.events[0].kind, ActuatorEvent::Kind::kBase);
  ASSERT_FALSE(lost.events.empty());
  EXPECT_EQ(lost.events[0].kind, ActuatorEvent::Kind::kArm);
  // the same run as arm-first asked for (the serial draws do not touch the world's stream
  // beyond the one seed drawn at the start)
  EXPECT_EQ(lost.events.size(), arm_first.events.size());
}

TEST(SerialFaults, TheStartUpExchangeDecidesTheConfigAndTheRebootTime) {
  Scenario s = shipped("reset-during-approach");
  sim::WorldModel model = s.world_model();
  auto boot_with = [&](const FaultSpec& serial) {
    Scenario t = s;
    t.faults = {serial};
    WorldDriver world(t, model, false);
    McuFaults mcu(t, world);
    return mcu.boot(1, 2'500'000);
  };
  // 100 ms each way: the Config comes 200 ms later, inside the window
  Boot b = boot_with(serial_delay(100));
  EXPECT_TRUE(b.config_from_host);
  EXPECT_EQ(b.to_run_us, kBootUs + 200'000);
  // 600 ms each way: too late for the 1 s window, the defaults after the whole window
  b = boot_with(serial_delay(600));
  EXPECT_FALSE(b.config_from_host);
  EXPECT_EQ(b.config, controller::telemetry::default_config());
  EXPECT_EQ(b.to_run_us, kBootNoConfigUs);
  // a loss window that ended before the reset changes nothing
  FaultSpec loss = serial_loss(1.0);
  loss.until_s = 1.0;
  b = boot_with(loss);
  EXPECT_TRUE(b.config_from_host);
  EXPECT_EQ(b.to_run_us, kBootUs);
}

TEST(SerialFaults, HealthyRunsDrawNothingMore) {
  // a delay of 0 draws nothing (no loss fault): the run is the healthy run
  Scenario s = shipped("reset-during-approach");
  s.faults.clear();
  const RunOutput healthy = run_native(s, false);
  s.faults = {serial_delay(0)};
  const RunOutput delayed = run_native(s, false);
  ASSERT_EQ(healthy.events.size(), delayed.events.size());
  for (size_t i = 0; i < healthy.events.size(); ++i) {
    EXPECT_EQ(healthy.events[i].t_us, delayed.events[i].t_us);
  }
}

}  // namespace
}  // namespace hribench::core
