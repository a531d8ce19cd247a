// What a base move is (docs/metrics.md, "Base moves"): starts from rest and turns of more
// than 45 degrees, for full-drive primitives and for continuously varied drives alike.
#include "hribench/core/base_move.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace hribench::core {
namespace {

// The drives that translate the base toward `deg` (robot frame) at `pct` of full drive:
// drive_i = pct d_i . (cos, sin), with d1 = (-1/2, sqrt3/2), d2 = (-1/2, -sqrt3/2),
// d3 = (1, 0).
struct Drive {
  int8_t d[3];
};
Drive toward(double deg, double pct = 100.0) {
  const double a = deg * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  const double r3 = std::sqrt(3.0) / 2.0;
  const auto q = [pct](double v) { return static_cast<int8_t>(std::lround(pct * v)); };
  return {{q(-0.5 * c + r3 * s), q(-0.5 * c - r3 * s), q(c)}};
}

TEST(BaseMoves, EveryStartAndEveryChangeOfPrimitiveCounts) {
  // the paper's primitives lie 60 deg apart (on the sensors' axes at 30 + 60 k)
  BaseMoveCounter c;
  const int8_t stop[3] = {0, 0, 0};
  EXPECT_TRUE(c.on_command(toward(30).d));        // start from rest
  EXPECT_TRUE(c.on_command(toward(90).d));        // the neighbouring primitive: 60 deg
  EXPECT_TRUE(c.on_command(toward(270).d));       // reversal: 180 deg
  EXPECT_FALSE(c.on_command(stop));               // a stop is not a move
  EXPECT_TRUE(c.on_command(toward(270).d));       // the same direction again, from rest
  EXPECT_FALSE(c.on_command(toward(270, 40).d));  // slower along the same line
}

TEST(BaseMoves, SpeedChangesAndSmallTurnsOfAContinuousCommandAreOneMove) {
  BaseMoveCounter c;
  int moves = 0;
  // 76 commands that slow from full drive to 25% along 0 deg, as a variable-speed
  // algorithm sends them: one move
  for (int i = 0; i < 76; ++i) moves += c.on_command(toward(0.0, 100.0 - i).d) ? 1 : 0;
  EXPECT_EQ(moves, 1);
  // then a steady turn to 100 deg in 10 deg steps: a new move once past 45 deg from 0
  // (at 50), and again past 45 deg from 50 (at 100)
  for (int deg = 10; deg <= 100; deg += 10) moves += c.on_command(toward(deg, 60.0).d) ? 1 : 0;
  EXPECT_EQ(moves, 3);
}

TEST(BaseMoves, ASpinCountsOnlyAsAStart) {
  BaseMoveCounter c;
  const int8_t spin[3] = {50, 50, 50};  // equal drives: rotation, no translation
  EXPECT_TRUE(c.on_command(spin));
  EXPECT_FALSE(c.on_command(toward(0).d));  // the first direction of a move under way
  EXPECT_FALSE(c.on_command(spin));
  EXPECT_FALSE(c.on_command(toward(40).d));  // 40 deg from 0: the same move
  EXPECT_TRUE(c.on_command(toward(50).d));   // 50 deg from 0
}

}  // namespace
}  // namespace hribench::core
