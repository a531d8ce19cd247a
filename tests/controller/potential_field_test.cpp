// The potential-field algorithm, decision by decision, on a scripted board: each sensor
// reads a set range; the log shows what the algorithm commands.
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hribench/controller/algorithm_set.h"
#include "hribench/controller/potential_field.h"
#include "range_board.h"
#include "test_support.h"

namespace hribench::controller {
namespace {

// The log entries that are not pings.
std::vector<std::string> commands(const std::vector<std::string>& log) {
  std::vector<std::string> out;
  for (const auto& e : log) {
    if (e.rfind("ping", 0) != 0) out.push_back(e);
  }
  return out;
}

struct Fixture {
  AlgorithmSet set;
  Algorithm& algorithm;
  RangeBoard board;
  explicit Fixture(const ParamValues& params)
      : algorithm(set.get(test_support::algorithm_named("potential-field"))) {
    algorithm.begin(board, params);
    board.log.clear();
  }
  Fixture() : Fixture(default_values(kPotentialFieldParams)) {}
  std::vector<std::string> pass() {
    board.log.clear();
    algorithm.loop(board);
    return board.log;
  }
};

TEST(PotentialField, TheBoardsEchoesReadBackAsTheRangesSet) {
  // the scripted board's echo stands for exactly the range set, at every range used here
  for (int mm : {150, 300, 400, 450, 500, 600, 900}) {
    RangeBoard board;
    board.set_range(0, mm);
    EXPECT_EQ(echo_to_range_mm(board.ping_echo_us(0)), mm);
  }
}

TEST(PotentialField, IsRegisteredWithItsParameters) {
  AlgorithmId id;
  ASSERT_TRUE(find_algorithm("potential-field", &id));
  EXPECT_EQ(id, test_support::algorithm_named("potential-field"));
  const ParamTable t = algorithm_params(id);
  ASSERT_EQ(t.count, 3);
  const ParamText* text = algorithm_param_text(id);
  EXPECT_STREQ(text[0].name, "influence_mm");
  EXPECT_EQ(t.limits[0].default_value, 800);
  EXPECT_STREQ(text[1].name, "gain_pct");
  EXPECT_EQ(t.limits[1].default_value, 200);
  EXPECT_STREQ(text[2].name, "deadband_pct");
  EXPECT_EQ(t.limits[2].default_value, 20);
}

TEST(PotentialField, BeginStopsTheWheelsAndStandsTheArmUp) {
  AlgorithmSet set;
  RangeBoard board;
  set.get(test_support::algorithm_named("potential-field"))
      .begin(board, default_values(kPotentialFieldParams));
  EXPECT_EQ(board.log, (std::vector<std::string>{"wheels 0 0 0", "arm 90 90"}));
}

TEST(PotentialField, SweepsAllSixThenCommandsNothingWhenNobodyIsInside) {
  Fixture f;
  f.board.set_range(0, 900);  // outside the 800 mm influence
  const auto log = f.pass();
  EXPECT_EQ(log, full_sweep());
}

TEST(PotentialField, OneReadingAtHalfTheInfluenceBacksAwayAtTopSpeedAlongItsAxis) {
  // sensor 1 (30 deg) at 400 mm: push 400 mm, speed 2 x 400 / 800 of the top: full +N
  // (heading 210 deg), arm tilted away from sensor 1
  Fixture f;
  f.board.set_range(0, 400);
  const auto log = f.pass();
  ASSERT_EQ(log.size(), 8u);
  EXPECT_EQ(log[5], "ping 6");  // the whole sweep comes before any command
  EXPECT_EQ(commands(log), (std::vector<std::string>{"wheels 0 100 -100", arm_away_from(0)}));
}

TEST(PotentialField, FartherReadingAsksLessSpeed) {
  // sensor 1 at 600 mm: push 200, half the top speed along 210 deg; past the 20 % deadband
  // the two wheels of +N get 20 + 80 / 2 = 60
  Fixture f;
  f.board.set_range(0, 600);
  EXPECT_EQ(commands(f.pass()), (std::vector<std::string>{"wheels 0 60 -60", arm_away_from(0)}));
  // closer, faster: 500 mm is push 300, 3/4 of the top speed, 20 + 60 = 80
  f.board.set_range(0, 500);
  EXPECT_EQ(commands(f.pass()), (std::vector<std::string>{"wheels 0 80 -80"}));  // same arm
}

TEST(PotentialField, EverySensorAloneDrivesItsAwayPrimitive) {
  for (uint8_t k = 0; k < kNumSensors; ++k) {
    Fixture f;
    f.board.set_range(k, 300);
    int8_t d[kNumWheels];
    primitive_drive(kAwayFromSensor[k], d);
    EXPECT_EQ(commands(f.pass()),
              (std::vector<std::string>{fmt::format("wheels {} {} {}", d[0], d[1], d[2]),
                                        arm_away_from(k)}))
        << "sensor " << k + 1;
  }
}

TEST(PotentialField, TwoFrontReadingsSumToStraightBack) {
  // sensors 1 (30 deg) and 6 (330 deg) at 500 mm: the sum points at 180 deg, straight back,
  // beyond reach, so scaled until wheel 3 (along x) is at full drive; wheels 1 and 2 then
  // turn at half its speed: 20 + 80 / 2 = 60. The arm: sensors 1 and 6 lie equally against
  // the sum, and the tie goes to the lower one
  Fixture f;
  f.board.set_range(0, 500);
  f.board.set_range(5, 500);
  EXPECT_EQ(commands(f.pass()), (std::vector<std::string>{"wheels 60 60 -100", arm_away_from(0)}));
}

TEST(PotentialField, OppositePushesCancelAndTheArmAnswersTheNearer) {
  // sensors 1 and 4 face each other: equal pushes cancel and the wheels stay still; the
  // arm leans away from the nearest reading, and of two at the same range the lower sensor
  Fixture f;
  f.board.set_range(0, 400);
  f.board.set_range(3, 400);
  EXPECT_EQ(commands(f.pass()), (std::vector<std::string>{arm_away_from(0)}));
}

TEST(PotentialField, WhenThePersonLeavesTheWheelsStopAndTheArmStandsUp) {
  Fixture f;
  f.board.set_range(2, 450);
  f.pass();
  f.board.clear();
  EXPECT_EQ(commands(f.pass()), (std::vector<std::string>{"wheels 0 0 0", "arm 90 90"}));
  EXPECT_EQ(commands(f.pass()), (std::vector<std::string>{}));  // and stays so
}

TEST(PotentialField, InfluenceParameterSetsWhereThePushStarts) {
  ParamValues p = default_values(kPotentialFieldParams);
  p.value[static_cast<uint8_t>(PotentialFieldParam::kInfluenceMm)] = 300;
  Fixture f(p);
  f.board.set_range(0, 400);  // outside 300 mm: nothing
  EXPECT_EQ(commands(f.pass()), (std::vector<std::string>{}));
  f.board.set_range(0, 150);  // push 150 of 300: full speed at gain 200
  EXPECT_EQ(commands(f.pass()), (std::vector<std::string>{"wheels 0 100 -100", arm_away_from(0)}));
}

TEST(PotentialField, DeadbandParameterIsTheDriveItStepsOver) {
  ParamValues p = default_values(kPotentialFieldParams);
  p.value[static_cast<uint8_t>(PotentialFieldParam::kDeadbandPct)] = 0;
  Fixture f(p);
  f.board.set_range(0, 600);  // half the top speed: drive 50 without a deadband
  EXPECT_EQ(commands(f.pass()), (std::vector<std::string>{"wheels 0 50 -50", arm_away_from(0)}));
}

TEST(PotentialField, StopsMidSweepWhenTheHostEnds) {
  Fixture f;
  f.board.set_range(0, 400);
  f.board.stop_after_pings(3);
  const auto log = f.pass();
  EXPECT_EQ(log, (std::vector<std::string>{"ping 1", "ping 2", "ping 3"}));
}

TEST(PotentialField, SensorAgainstPicksTheBearingOppositeTheSum) {
  for (uint8_t k = 0; k < kNumSensors; ++k) {
    const double a = (kSensorBearingDeg[k] + 180) * 3.14159265358979 / 180.0;
    const auto fx = static_cast<int32_t>(std::lround(1000 * std::cos(a)));
    const auto fy = static_cast<int32_t>(std::lround(1000 * std::sin(a)));
    EXPECT_EQ(PotentialField::sensor_against(fx, fy), k);
  }
}

}  // namespace
}  // namespace hribench::controller
