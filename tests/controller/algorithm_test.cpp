// The paper's algorithms, decision by decision, on a scripted board (no simulator).
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hribench/controller/algorithm_set.h"

namespace hribench::controller {
namespace {

using ::testing::ElementsAreArray;

// Echo of a 30 cm target (inside the 50 cm safe distance) and of silence.
constexpr uint32_t kNearEchoUs = 1748;  // 1748 * 0.1716 = 300 mm
constexpr uint32_t kSilenceUs = 38000;

// Answers pings from a script and records every call as text. Time advances by the
// echo time and by waits, as on the robot.
class ScriptedBoard final : public Board {
 public:
  // pings of `sensor` read near for its next `count` pings
  void near(uint8_t sensor, int count) { near_left_[sensor] = count; }

  uint32_t now_us() override { return t_us_; }
  uint32_t ping_echo_us(uint8_t sensor) override {
    const bool near = near_left_[sensor] > 0;
    if (near) --near_left_[sensor];
    log.push_back(fmt::format("ping {}{}", sensor + 1, near ? " near" : ""));
    const uint32_t echo = near ? kNearEchoUs : kSilenceUs;
    t_us_ += echo;
    return echo;
  }
  void set_wheels(const int8_t d[kNumWheels]) override {
    log.push_back(fmt::format("wheels {} {} {}", d[0], d[1], d[2]));
  }
  void set_arm(ArmPose p) override {
    log.push_back(fmt::format("arm {} {}", p.servo1_deg, p.servo2_deg));
  }
  void wait_ms(uint16_t ms) override {
    log.push_back(fmt::format("wait {}", ms));
    t_us_ += ms * 1000u;
  }

  std::vector<std::string> log;

 private:
  int near_left_[kNumSensors] = {};
  uint32_t t_us_ = 0;
};

std::vector<std::string> silent_pings(int from, int to) {
  std::vector<std::string> out;
  for (int k = from; k <= to; ++k) out.push_back(fmt::format("ping {}", k));
  return out;
}

std::string wheels_away(int k) {
  const auto& w = kPrimitives[static_cast<int>(kAwayFromSensor[k])].wheel;
  return fmt::format("wheels {} {} {}", w[0] * 100, w[1] * 100, w[2] * 100);
}

std::string arm_away(int k) {
  return fmt::format("arm {} {}", kArmGeometric[k].servo1_deg, kArmGeometric[k].servo2_deg);
}

// One loop pass with sensor k reading near on `count` consecutive pings.
std::vector<std::string> one_pass(AlgorithmId id, int k, int count) {
  AlgorithmSet set;
  Algorithm& algorithm = set.get(id);
  ScriptedBoard board;
  algorithm.begin(board, default_values(kPaperParams));
  board.log.clear();
  board.near(static_cast<uint8_t>(k), count);
  algorithm.loop(board);
  return board.log;
}

std::vector<std::string> concat(std::initializer_list<std::vector<std::string>> parts) {
  std::vector<std::string> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

TEST(ArmFirst, PersistentStimulusOnEachSensorMovesTheArmThenTheBaseAwayFromIt) {
  for (int k = 0; k < kNumSensors; ++k) {
    const auto expect = concat({silent_pings(1, k),
                                {fmt::format("ping {} near", k + 1), arm_away(k), "wait 200",
                                 fmt::format("ping {} near", k + 1), wheels_away(k), "wait 500"},
                                silent_pings(k + 2, 6)});
    EXPECT_THAT(one_pass(AlgorithmId::kArmFirst, k, 2), ElementsAreArray(expect))
        << "sensor " << k + 1;
  }
}

TEST(ArmFirst, StimulusGoneOnTheRemeasureMovesOnlyTheArm) {
  for (int k = 0; k < kNumSensors; ++k) {
    const auto expect = concat({silent_pings(1, k),
                                {fmt::format("ping {} near", k + 1), arm_away(k), "wait 200",
                                 fmt::format("ping {}", k + 1)},
                                silent_pings(k + 2, 6)});
    EXPECT_THAT(one_pass(AlgorithmId::kArmFirst, k, 1), ElementsAreArray(expect))
        << "sensor " << k + 1;
  }
}

TEST(BaseFirst, PersistentStimulusOnEachSensorMovesTheBaseThenTheArmAwayFromIt) {
  for (int k = 0; k < kNumSensors; ++k) {
    const auto expect = concat({silent_pings(1, k),
                                {fmt::format("ping {} near", k + 1), wheels_away(k), "wait 500",
                                 fmt::format("ping {} near", k + 1), arm_away(k), "wait 200"},
                                silent_pings(k + 2, 6)});
    EXPECT_THAT(one_pass(AlgorithmId::kBaseFirst, k, 2), ElementsAreArray(expect))
        << "sensor " << k + 1;
  }
}

TEST(BaseFirst, StimulusGoneOnTheRemeasureMovesOnlyTheBase) {
  for (int k = 0; k < kNumSensors; ++k) {
    const auto expect = concat({silent_pings(1, k),
                                {fmt::format("ping {} near", k + 1), wheels_away(k), "wait 500",
                                 fmt::format("ping {}", k + 1)},
                                silent_pings(k + 2, 6)});
    EXPECT_THAT(one_pass(AlgorithmId::kBaseFirst, k, 1), ElementsAreArray(expect))
        << "sensor " << k + 1;
  }
}

TEST(PaperAlgorithms, ArmStaysBentAndBaseKeepsMovingUntilAClearSweepThenBothReset) {
  AlgorithmSet set;
  Algorithm& algorithm = set.get(AlgorithmId::kArmFirst);
  ScriptedBoard board;
  algorithm.begin(board, default_values(kPaperParams));
  board.near(2, 4);  // sensor 3 near for two passes
  algorithm.loop(board);
  board.log.clear();
  algorithm.loop(board);
  // second pass: the arm is already away, so no new arm command and no arm wait
  EXPECT_THAT(board.log,
              ElementsAreArray(concat({silent_pings(1, 2),
                                       {"ping 3 near", "ping 3 near", wheels_away(2), "wait 500"},
                                       silent_pings(4, 6)})));
  board.log.clear();
  algorithm.loop(board);  // a clear sweep: stop and upright
  EXPECT_THAT(board.log,
              ElementsAreArray(concat({silent_pings(1, 6), {"wheels 0 0 0", "arm 90 90"}})));
  board.log.clear();
  algorithm.loop(board);  // already at rest: nothing commanded
  EXPECT_THAT(board.log, ElementsAreArray(silent_pings(1, 6)));
}

TEST(PaperAlgorithms, PaperMappingUsesTableTwo) {
  AlgorithmSet set;
  Algorithm& algorithm = set.get(AlgorithmId::kArmFirst);
  ScriptedBoard board;
  ParamValues params = default_values(kPaperParams);
  params.value[static_cast<uint8_t>(PaperParam::kArmMapping)] =
      static_cast<int32_t>(ArmMapping::kPaper);
  algorithm.begin(board, params);
  board.log.clear();
  board.near(3, 1);
  algorithm.loop(board);
  EXPECT_EQ(board.log[4], "arm 135 90");  // Table II, sensor 4
}

TEST(PaperAlgorithms, ReadingAtTheSafeDistanceIsSafe) {
  // 500 mm is not "below the safe area"; 499 mm is
  EXPECT_EQ(echo_to_range_mm(2914), 500);
  EXPECT_EQ(echo_to_range_mm(2907), 499);
}

TEST(Registry, NamesRoundTrip) {
  for (uint8_t i = 0; i < kNumAlgorithms; ++i) {
    AlgorithmId id;
    ASSERT_TRUE(find_algorithm(algorithm_name(static_cast<AlgorithmId>(i)), &id));
    EXPECT_EQ(static_cast<uint8_t>(id), i);
  }
  AlgorithmId id;
  EXPECT_FALSE(find_algorithm("arm-firs", &id));
  EXPECT_FALSE(find_algorithm("arm-first-", &id));
}

}  // namespace
}  // namespace hribench::controller
