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
  EXPECT_EQ(ssm_speed_pct(239, 300), 21);  // 100 * 61 / 300 = 20.3, rounded up
  EXPECT_EQ(ssm_speed_pct(300, 300), 0);
  EXPECT_EQ(ssm_speed_pct(2000, 300), 0);
}

TEST(SsmSpeed, InsideTheBandNeverUnderTheLeastSpeed) {
  // 100 * 60 / 300 = 20 exactly; further out the linear scale would give less, and the
  // least speed holds: one mm inside the band's edge flees at 20 %, at the edge it stands
  EXPECT_EQ(ssm_speed_pct(240, 300), 20);
  EXPECT_EQ(ssm_speed_pct(271, 300), 20);  // 9.7 % on the line
  EXPECT_EQ(ssm_speed_pct(299, 300), 20);  // 0.3 % on the line
  EXPECT_EQ(ssm_speed_pct(300, 300), 0);
  // a narrow band: every margin inside it flees at the least speed or faster
  EXPECT_EQ(ssm_speed_pct(5, 10), 50);
  EXPECT_EQ(ssm_speed_pct(9, 10), 20);  // 10 % on the line
}

TEST(SsmSpeed, TheLeastSpeedCrossesATieWithinAPass) {
  // the rule's reason (ssm_controller.h): at the least speed and the default top speed
  // the margin d - S_p grows by (1 - tan 15 deg) * 205 * 0.20 = 30 mm/s, so the two sides'
  // ranges, at most a tie (5 mm) apart, both leave the band within 0.2 s, a loop pass
  const ParamValues v = default_values(kSsmParams);
  const int32_t top_mmps = v.value[static_cast<uint8_t>(SsmParam::kTopSpeedMmps)];
  const int32_t margin_rate_mmps =
      (1000 - kSsmConeTanMilli) * top_mmps * kSsmLeastSpeedPct / 100 / 1000;
  EXPECT_EQ(margin_rate_mmps, 30);
  EXPECT_GE(margin_rate_mmps * 200 / 1000, static_cast<int32_t>(kTieToleranceMm));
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
  // band: 100 * 29 / 300 = 9.7 %, under the least speed, so 20 %, over the 20 % deadband
  // a drive of 20 + 80 * 20 / 100 = 36; outside the stop distance: arm upright
  board.set_range(0, 800);
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(with(full_sweep(), {wheels_of(kAwayFromSensor[0], 36)})));
  // 60 cm: S_p = 312 + 3 + 161 = 476 mm (v_r 0: fleeing straight away), margin 124 ->
  // 100 * 176 / 300 = 58.7, rounded up to 59 %: a drive of 20 + 80 * 0.59 = 67
  board.set_range(0, 600);
  board.log.clear();
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(with(full_sweep(), {wheels_of(kAwayFromSensor[0], 67)})));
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
  // full speed: v_r = 205 mm/s enters S_p and the robot flees harder than it would from a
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
  // T_r 193 ms (this pass); S_p = (1600 + 205) * 0.193 + 3 + 161 = 512 mm: margin 88 ->
  // 100 * 212 / 300 = 71%, a drive of 20 + 80 * 0.71 = 77 over the deadband, fleeing from
  // sensor 4 straight toward sensor 1; arm upright
  EXPECT_THAT(board.log, ElementsAreArray(
                             with(full_sweep(), {wheels_of(kAwayFromSensor[3], 77), "arm 90 90"})));
}

TEST(Ssm, AFleeKeepsItsHeadingWhileItFacesAwayFromTheNearest) {
  // fleeing from sensor 1 straight toward sensor 4; then the person reads nearest on
  // sensor 2 (index 1), the heading (index 3) is 2 sensors on from it: still away, kept,
  // where a fresh choice would have turned toward sensor 5 (index 4)
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("ssm"));
  RangeBoard board;
  a.begin(board, default_values(kSsmParams));
  board.set_range(0, 300);
  a.loop(board);
  EXPECT_THAT(board.log, testing::Contains(wheels_of(kAwayFromSensor[0], 100)));
  board.set_range(0, 0);
  board.set_range(1, 300);
  board.log.clear();
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(with(full_sweep(), {arm_away_from(1)})));
  // the nearest on sensor 4 (index 3), right ahead: the heading is chosen afresh, away
  board.set_range(1, 0);
  board.set_range(3, 300);
  board.log.clear();
  a.loop(board);
  EXPECT_THAT(
      board.log,
      ElementsAreArray(with(full_sweep(), {wheels_of(kAwayFromSensor[3], 100), arm_away_from(3)})));
}

TEST(SsmDrive, TheFleeSpeedIsCommandedOverTheDeadband) {
  // D + (100 - D) speed / 100, rounded; 0 stays 0 and full stays full
  EXPECT_EQ(ssm_drive_pct(0, 20), 0);
  EXPECT_EQ(ssm_drive_pct(1, 20), 21);
  EXPECT_EQ(ssm_drive_pct(20, 20), 36);  // the least speed: the step at the band's edge
  EXPECT_EQ(ssm_drive_pct(50, 20), 60);
  EXPECT_EQ(ssm_drive_pct(100, 20), 100);
  // a wide deadband: 10 * 1 / 100 rounds to 0 above it, and the drive is still D + 1
  EXPECT_EQ(ssm_drive_pct(1, 90), 91);
  EXPECT_EQ(ssm_drive_pct(20, 90), 92);
  // no deadband: the speed itself, as before the parameter
  EXPECT_EQ(ssm_drive_pct(10, 0), 10);
  EXPECT_EQ(ssm_drive_pct(71, 0), 71);
}

TEST(Ssm, WithNoDeadbandTheDriveIsTheSpeedItself) {
  AlgorithmSet set;
  Algorithm& a = set.get(test_support::algorithm_named("ssm"));
  RangeBoard board;
  ParamValues v = default_values(kSsmParams);
  v.value[static_cast<uint8_t>(SsmParam::kDeadbandPct)] = 0;
  a.begin(board, v);
  board.log.clear();
  board.set_range(0, 800);  // the least 20 % as in MarginInsideTheBandScalesTheDrive
  a.loop(board);
  EXPECT_THAT(board.log, ElementsAreArray(with(full_sweep(), {wheels_of(kAwayFromSensor[0], 20)})));
}

}  // namespace
}  // namespace hribench::controller
