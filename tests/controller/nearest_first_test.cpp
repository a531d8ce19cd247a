// nearest-first, decision by decision, on a scripted board; and the tie rule of sweep.h.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hribench/controller/algorithm_set.h"
#include "hribench/controller/nearest_first.h"
#include "range_board.h"
#include "test_support.h"

namespace hribench::controller {
namespace {

using ::testing::ElementsAreArray;

ParamValues params(int order) {
  ParamValues v = default_values(kNearestFirstParams);
  v.value[static_cast<uint8_t>(NearestFirstParam::kOrder)] = order;
  return v;
}

TEST(NearestFirst, AnswersTheNearestIntrusionNotTheFirstInSweepOrder) {
  // sensor 2 at 40 cm and sensor 5 at 20 cm: the paper's algorithms answer sensor 2 first;
  // nearest-first reads all six, then tilts the arm and moves the base away from sensor 5
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("nearest-first"));
  RangeBoard board;
  a.begin(board, params(0));
  board.log.clear();
  board.set_range(1, 400);
  board.set_range(4, 200);
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(
                             with(full_sweep(), {arm_away_from(4), "wait 200", "ping 5",
                                                 wheels_of(kAwayFromSensor[4], 100), "wait 500"})));
}

TEST(NearestFirst, BaseFirstOrderMovesTheBaseFirst) {
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("nearest-first"));
  RangeBoard board;
  a.begin(board, params(1));
  board.log.clear();
  board.set_range(2, 300);
  a.loop(board);
  EXPECT_THAT(board.log,
              ElementsAreArray(with(full_sweep(), {wheels_of(kAwayFromSensor[2], 100), "wait 500",
                                                   "ping 3", arm_away_from(2), "wait 200"})));
}

TEST(NearestFirst, NobodyInsideRelaxesOnceThenCommandsNothing) {
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("nearest-first"));
  RangeBoard board;
  a.begin(board, params(0));
  board.set_range(0, 300);
  a.loop(board);
  board.set_range(0, 600);  // outside the 500 mm safe distance
  board.log.clear();
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(with(full_sweep(), {"wheels 0 0 0", "arm 90 90"})));
  board.log.clear();
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(full_sweep()));
}

TEST(NearestFirst, IntrusionGoneOnTheRemeasureMovesOnlyTheArm) {
  // the re-measure reads silence: no base move
  struct Gone final : Board {
    int pings = 0;
    std::vector<std::string> log;
    uint32_t now_us() override { return 0; }
    uint32_t ping_echo_us(uint8_t s) override {
      ++pings;
      return s == 3 && pings <= 6 ? 1748u : 38000u;  // sensor 4 at 30 cm, then gone
    }
    void set_wheels(const int8_t d[kNumWheels]) override {
      log.push_back(fmt::format("wheels {} {} {}", d[0], d[1], d[2]));
    }
    void set_arm(ArmPose p) override {
      log.push_back(fmt::format("arm {} {}", p.servo1_deg, p.servo2_deg));
    }
    void wait_ms(uint16_t ms) override { log.push_back(fmt::format("wait {}", ms)); }
  } board;
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("nearest-first"));
  a.begin(board, params(0));
  board.log.clear();
  a.loop(board);
  EXPECT_EQ(board.pings, 7);
  EXPECT_THAT(board.log, ElementsAreArray(std::vector<std::string>{arm_away_from(3), "wait 200"}));
}

TEST(NearestFirst, ReadingExactlyAtTheSafeDistanceIsNotAnIntrusion) {
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("nearest-first"));
  RangeBoard board;
  a.begin(board, params(0));
  board.log.clear();
  board.set_range(0, 500);
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(full_sweep()));
}

TEST(TieBreaking, EqualRangesGoToTheLowestSensorIndex) {
  SweepRanges s{{4000, 4000, 700, 4000, 700, 4000}};
  EXPECT_EQ(nearest_sensor(s), 2);
}

TEST(TieBreaking, RangesWithinFiveMillimetresTieAndSixDoNot) {
  // a wall read by sensors 3 and 5 at 700 and 695 mm: within kTieToleranceMm, sensor 3
  SweepRanges s{{4000, 4000, 700, 4000, 695, 4000}};
  EXPECT_EQ(kTieToleranceMm, 5);
  EXPECT_EQ(nearest_sensor(s), 2);
  s.range_mm[4] = 694;  // 6 mm nearer: sensor 5 is the nearest
  EXPECT_EQ(nearest_sensor(s), 4);
}

TEST(TieBreaking, NothingHeardReadsAsFree) {
  AlgorithmSet set;
  RangeBoard board;  // every sensor silent
  SweepRanges s;
  sweep_all(board, &s);
  for (int k = 0; k < kNumSensors; ++k) EXPECT_EQ(s.range_mm[k], kFreeRangeMm);
  EXPECT_EQ(nearest_sensor(s), 0);
}

}  // namespace
}  // namespace hribench::controller
