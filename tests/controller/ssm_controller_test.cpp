// ssm, decision by decision, on a scripted board: S_p in integer mm, the speed scaling,
// the choice of where to flee, and what one loop pass commands.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hribench/controller/algorithm_set.h"
#include "hribench/controller/ssm_controller.h"
#include "range_board.h"
#include "test_support.h"

namespace hribench::controller {
namespace {

using ::testing::ElementsAreArray;

TEST(SsmSeparation, DefaultsGiveHalfAMetreAtABareSweep) {
  // T_r 231 ms (docs/ssm.md's bare sweep), robot standing, person at 510 mm:
  // S_h = 1600 * 0.231 = 370 mm, Z_d = 3 + 510 * 0.268 = 140 mm, S_p = 510 mm
  const ParamValues v = default_values(kSsmParams);
  EXPECT_EQ(ssm_separation_mm(v, 510, 0, 231), 510u);
  // driving toward the person at 204 mm/s adds v_r T_r = 47 mm
  EXPECT_EQ(ssm_separation_mm(v, 510, 204, 231), 557u);
}

TEST(SsmSeparation, EveryDeclaredTermAdds) {
  ParamValues v = default_values(kSsmParams);
  const uint32_t base = ssm_separation_mm(v, 1000, 0, 200);  // 320 + 3 + 268
  EXPECT_EQ(base, 591u);
  v.value[static_cast<uint8_t>(SsmParam::kIntrusionDistanceMm)] = 850;
  v.value[static_cast<uint8_t>(SsmParam::kPositionUncertaintyMm)] = 20;
  v.value[static_cast<uint8_t>(SsmParam::kStoppingTimeMs)] = 100;  // + 1600 * 0.1
  EXPECT_EQ(ssm_separation_mm(v, 1000, 0, 200), base + 850 + 20 + 160);
}

TEST(SsmSpeed, FullInsideSPNoneBeyondTheBandLinearBetween) {
  EXPECT_EQ(ssm_speed_pct(-50, 300), 100);
  EXPECT_EQ(ssm_speed_pct(0, 300), 100);
  EXPECT_EQ(ssm_speed_pct(150, 300), 50);
  EXPECT_EQ(ssm_speed_pct(299, 300), 1);  // rounded up: still moving
  EXPECT_EQ(ssm_speed_pct(300, 300), 0);
  EXPECT_EQ(ssm_speed_pct(2000, 300), 0);
}

TEST(SsmFlee, StraightAwayWhenItIsFree) {
  SweepRanges s{{300, 4000, 4000, 4000, 4000, 4000}};
  EXPECT_EQ(ssm_flee_sensor(s, 0), 3);
  s.range_mm[3] = 1000;  // a wall 1 m behind still counts as free
  EXPECT_EQ(ssm_flee_sensor(s, 0), 3);
}

TEST(SsmFlee, AWallBehindSendsItSideways) {
  // person at sensor 1, a wall 40 cm behind (sensor 4): the freer of sensors 3 and 5
  SweepRanges s{{300, 4000, 4000, 400, 4000, 4000}};
  EXPECT_EQ(ssm_flee_sensor(s, 0), 2);  // tie between 3 and 5: the one at nearest + 2
  s.range_mm[2] = 900;
  EXPECT_EQ(ssm_flee_sensor(s, 0), 4);
}

TEST(Ssm, PersonInsideSPFleesAtFullDriveWithTheArmAway) {
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("ssm"));
  RangeBoard board;
  a.begin(board, default_values(kSsmParams));
  board.log.clear();
  // 30 cm at sensor 1: T_r = 1748 + 5 * 38000 us = 192 ms, S_p = 307 + 3 + 80 = 390 mm
  board.set_range(0, 300);
  a.loop(board);
  EXPECT_THAT(
      board.log,
      ElementsAreArray(with(full_sweep(), {wheels_of(kAwayFromSensor[0], 100), arm_away_from(0)})));
}

TEST(Ssm, MarginInsideTheBandScalesTheDrive) {
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("ssm"));
  RangeBoard board;
  a.begin(board, default_values(kSsmParams));
  board.log.clear();
  // 80 cm at sensor 1: T_r 195 ms, S_p = 312 + 3 + 214 = 529 mm, margin 271 of a 300 mm
  // band: 100 * 29 / 300 = 9.7, rounded up to 10%; outside the stop distance: arm upright
  board.set_range(0, 800);
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(with(full_sweep(), {wheels_of(kAwayFromSensor[0], 10)})));
  // nobody nearer than 4 m: the base stops
  board.set_range(0, 0);
  board.log.clear();
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(with(full_sweep(), {"wheels 0 0 0"})));
}

TEST(Ssm, PersonInFrontOfAWallDoesNotPinTheRobot) {
  // person 30 cm at sensor 1, wall 40 cm behind at sensor 4: the robot leaves toward
  // sensor 3 (a side at 120 deg from the person), never stops while inside S_p
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("ssm"));
  RangeBoard board;
  a.begin(board, default_values(kSsmParams));
  board.set_range(0, 300);
  board.set_range(3, 400);
  for (int pass = 0; pass < 5; ++pass) {
    a.loop(board);
    EXPECT_TRUE(board.drive[0] != 0 || board.drive[1] != 0 || board.drive[2] != 0) << pass;
  }
  const auto& w = kPrimitives[static_cast<int>(kAwayFromSensor[5])].wheel;  // toward sensor 3
  EXPECT_EQ(board.drive[0], w[0] * 100);
  EXPECT_EQ(board.drive[1], w[1] * 100);
  EXPECT_EQ(board.drive[2], w[2] * 100);
}

TEST(Ssm, DrivingTowardTheNearestReadingCountsInSP) {
  // after fleeing from sensor 1 toward sensor 4, a reading on sensor 4 is approached at
  // full speed: v_r = 204 mm/s enters S_p and the robot flees harder than it would from a
  // standing start (58%: margin 600 - 309 - 164 = 127 mm)
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("ssm"));
  RangeBoard board;
  a.begin(board, default_values(kSsmParams));
  board.set_range(0, 300);
  a.loop(board);  // full drive toward sensor 4
  board.set_range(0, 0);
  board.set_range(3, 600);
  board.log.clear();
  a.loop(board);
  // T_r 193 ms (this pass); S_p = (1600 + 204) * 0.193 + 3 + 161 = 512 mm: margin 88 ->
  // 100 * 212 / 300 = 71%, fleeing from sensor 4 straight toward sensor 1; arm upright
  EXPECT_THAT(board.log, ElementsAreArray(
                             with(full_sweep(), {wheels_of(kAwayFromSensor[3], 71), "arm 90 90"})));
}

}  // namespace
}  // namespace hribench::controller
