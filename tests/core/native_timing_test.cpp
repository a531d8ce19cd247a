// The native board's timing model, calibrated on the firmware (docs/timing.md): loop
// periods and servo frames a person can work out by hand from core::kFirmwareCosts.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hribench/controller/telemetry.h"
#include "hribench/core/native_board.h"
#include "hribench/core/runner.h"

namespace hribench::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr FirmwareCosts kC = kFirmwareCosts;

Scenario one_person(double clearance_m, int sensor, controller::AlgorithmId algorithm) {
  Scenario s;
  s.name = "timing";
  s.duration_s = 5.0;
  s.robot.algorithm = algorithm;
  sim::HumanSpec h;
  h.start =
      (0.25 + clearance_m + h.radius_m) * sim::unit(controller::kSensorBearingDeg[sensor] * kDeg);
  s.humans.push_back(h);
  return s;
}

TEST(NativeTiming, AnIdleLoopIsSixSilentPingsAStateFrameAndTheLoopFrame) {
  // nobody within 4 m: every ping waits out the module's 38 ms no-echo pulse
  const RunOutput r = run_native(one_person(5.0, 0, controller::AlgorithmId::kArmFirst), false);
  const int64_t ping_us = kC.ping_setup_us + 10 + 200 + 38000 + kC.ping_finish_us;
  const int64_t loop_us = 6 * ping_us + kC.state_setup_us + kC.state_us + kC.loop_us;
  EXPECT_EQ(loop_us, 231227);  // 6 x 38,467 + 20 + 215 + 190
  EXPECT_NEAR(r.summary.mean_loop_s, loop_us * 1e-6, 1e-9);
}

TEST(NativeTiming, ANewArmPoseActsWhenThePulseOfTheNextServoFrameEnds) {
  // arm-first, a person 30 cm from sensor 2 (90 deg): the first ping (sensor 1) hears
  // nothing (38.5 ms), the second answers (2.2 ms), the State frame follows; set_arm comes
  // at about 41 ms, after the 23 ms write point but before the 43 ms one, so the pose rides
  // the frame that starts at 60 ms and acts when its 2 ms pulse ends
  const RunOutput r = run_native(one_person(0.3, 1, controller::AlgorithmId::kArmFirst), false);
  const ActuatorEvent* arm = nullptr;
  for (const ActuatorEvent& e : r.events) {
    if (e.kind == ActuatorEvent::Kind::kArm && e.arm.servo1_deg != 90) {
      arm = &e;
      break;
    }
  }
  ASSERT_NE(arm, nullptr);
  const controller::ArmPose want = controller::kArmGeometric[1];  // 135/90
  EXPECT_EQ(arm->arm.servo1_deg, want.servo1_deg);
  const int64_t pulse_us = std::max(controller::servo_pulse_ticks(want.servo1_deg),
                                    controller::servo_pulse_ticks(want.servo2_deg)) /
                           2;
  EXPECT_EQ(pulse_us, 2000);
  EXPECT_EQ(arm->t_us, 3 * kC.servo_frame_us + pulse_us);
  // and the reaction latency counts from that instant: the intrusion is there from t = 0
  ASSERT_TRUE(r.summary.reaction_latency_s.has_value());
  EXPECT_NEAR(*r.summary.reaction_latency_s, 0.062, 1e-9);
}

}  // namespace
}  // namespace hribench::core
