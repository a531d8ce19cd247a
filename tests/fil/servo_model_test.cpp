// The simulated servos (fil/src/servo_model.h), driven by hand: pulse edges in AVR cycles
// (16 per us) decode to angles, a pose once both pulses of a frame have ended.
#include "servo_model.h"

#include <cstdint>

#include <gtest/gtest.h>

#include "hribench/controller/actuation.h"

namespace hribench::fil {
namespace {

using Edge = ServoModel::Edge;
constexpr uint64_t kCyclesPerUs = 16;

// one pulse of `width_us` on servo `s` starting at `start_cycle`; returns the fall's edge
Edge pulse(ServoModel& servos, int s, uint64_t start_cycle, uint64_t width_us) {
  EXPECT_EQ(servos.edge(s, true, start_cycle), Edge::kNone);
  return servos.edge(s, false, start_cycle + width_us * kCyclesPerUs);
}

TEST(ServoModel, BothPulsesOfAFrameGiveThePose) {
  ServoModel servos;
  servos.power_on(0);
  EXPECT_EQ(servos.pose(), controller::kArmUpright);
  // 500 us is 0 deg, 2500 us 180 deg, 1000 us 45 deg
  EXPECT_EQ(pulse(servos, 0, 100, 1000), Edge::kNone);
  EXPECT_EQ(servos.pose(), controller::kArmUpright);
  EXPECT_EQ(pulse(servos, 1, 100, 2500), Edge::kPoseReady);
  EXPECT_EQ(servos.pose(), (controller::ArmPose{45, 180}));
  // the next frame starts afresh: one servo's pulse alone is not a pose
  EXPECT_EQ(pulse(servos, 1, 320100, 1500), Edge::kNone);
  EXPECT_EQ(pulse(servos, 0, 320100, 500), Edge::kPoseReady);
  EXPECT_EQ(servos.pose(), (controller::ArmPose{0, 90}));
}

TEST(ServoModel, DecodesTheFirmwarePulseOfEveryAngle) {
  ServoModel servos;
  servos.power_on(0);
  uint64_t t = 0;
  for (int deg = 0; deg <= 180; ++deg) {
    // the firmware's pulse: servo_pulse_ticks half-microsecond ticks
    const uint64_t cycles = controller::servo_pulse_ticks(static_cast<uint8_t>(deg)) * 8u;
    ASSERT_EQ(servos.edge(0, true, t), Edge::kNone);
    ASSERT_EQ(servos.edge(1, true, t), Edge::kNone);
    ASSERT_EQ(servos.edge(0, false, t + cycles), Edge::kNone);
    ASSERT_EQ(servos.edge(1, false, t + 24000), Edge::kPoseReady);
    ASSERT_EQ(servos.pose(), (controller::ArmPose{static_cast<uint8_t>(deg), 90})) << deg;
    t += 320000;  // 20 ms frames
  }
}

TEST(ServoModel, PulsesBeforePowerOnAndGlitchesAreNotPoses) {
  ServoModel servos;
  // before the run LED: no pulse counts
  EXPECT_EQ(pulse(servos, 0, 0, 1000), Edge::kNone);
  // a rise before power-on and its fall after it: the boot code's set-up, not a pulse
  EXPECT_EQ(servos.edge(1, true, 500), Edge::kNone);
  servos.power_on(1000);
  EXPECT_EQ(servos.edge(1, false, 1000 + 1000 * kCyclesPerUs), Edge::kNone);
  // a fall without a rise
  EXPECT_EQ(servos.edge(0, false, 90000), Edge::kNone);
  // shorter than 400 us or longer than 2600 us: ignored
  EXPECT_EQ(pulse(servos, 0, 100000, 399), Edge::kBadPulse);
  EXPECT_EQ(pulse(servos, 0, 200000, 2601), Edge::kBadPulse);
  EXPECT_EQ(servos.pose(), controller::kArmUpright);
  // servo 0 never completed a good pulse, so servo 1's alone is not yet a pose
  EXPECT_EQ(pulse(servos, 1, 400000, 1000), Edge::kNone);
  EXPECT_EQ(pulse(servos, 0, 400000, 2000), Edge::kPoseReady);
  EXPECT_EQ(servos.pose(), (controller::ArmPose{135, 45}));
}

}  // namespace
}  // namespace hribench::fil
