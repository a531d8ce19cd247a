// distance_to_box and squared_distance_to_box against their definitions; wrap_angle_rad
// against std::remainder.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/sim/geometry.h"

namespace hribench::sim {
namespace {

// The distance as defined: the root of the clamped offsets by hypot.
double reference_distance_m(const Box& box, const Vec2& p) {
  const double dx = std::max({box.min.x() - p.x(), 0.0, p.x() - box.max.x()});
  const double dy = std::max({box.min.y() - p.y(), 0.0, p.y() - box.max.y()});
  return std::hypot(dx, dy);
}

TEST(DistanceToBox, IsHypotOfTheOffsetsToTheBitBesideAtACornerAndInside) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-8.0, 8.0);
  const Box wall{{-6.0, 3.0}, {6.0, 3.2}};
  const Box zero_corner{{-0.0, 0.0}, {0.0, 1.0}};  // signed zeros in the offsets
  int beside = 0, corner = 0, inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 p(coord(rng), coord(rng));
    for (const Box& box : {wall, zero_corner}) {
      const double d = distance_to_box(box, p);
      ASSERT_EQ(std::bit_cast<uint64_t>(d), std::bit_cast<uint64_t>(reference_distance_m(box, p)))
          << p.transpose();
      const bool in_x = p.x() >= box.min.x() && p.x() <= box.max.x();
      const bool in_y = p.y() >= box.min.y() && p.y() <= box.max.y();
      (in_x && in_y ? inside : in_x || in_y ? beside : corner)++;
    }
  }
  // points on the box's own lines and on zero: each branch to the bit
  for (const Vec2& p : {Vec2(-0.0, 0.0), Vec2(0.0, -0.0), Vec2(-0.0, 2.0), Vec2(0.0, -3.0),
                        Vec2(-6.0, 3.0), Vec2(6.0, 3.2), Vec2(7.0, 3.2), Vec2(-6.0, 9.0)}) {
    for (const Box& box : {wall, zero_corner}) {
      EXPECT_EQ(std::bit_cast<uint64_t>(distance_to_box(box, p)),
                std::bit_cast<uint64_t>(reference_distance_m(box, p)))
          << p.transpose();
    }
  }
  EXPECT_GT(beside, 1000);
  EXPECT_GT(corner, 1000);
  EXPECT_GT(inside, 10);
}

TEST(DistanceToBox, SquaredIsTheSumOfTheSquaredOffsets) {
  const Box box{{-1.0, -1.0}, {1.0, 2.0}};
  EXPECT_EQ(squared_distance_to_box(box, Vec2(0.0, 0.0)), 0.0);
  EXPECT_EQ(squared_distance_to_box(box, Vec2(3.0, 0.5)), 4.0);
  EXPECT_EQ(squared_distance_to_box(box, Vec2(0.5, -4.0)), 9.0);
  EXPECT_EQ(squared_distance_to_box(box, Vec2(4.0, 6.0)), 9.0 + 16.0);
}

// wrap_angle_rad skips the libm call for angles already in [-pi, pi]: every angle, on either
// side of the bounds by an ulp and far from them, must come out as remainder's, to the bit
TEST(WrapAngle, IsRemaindersToTheBit) {
  constexpr double kPi = std::numbers::pi, kInf = std::numeric_limits<double>::infinity();
  std::vector<double> angles = {0.0,       -0.0,   kPi, -kPi, 2.0 * kPi, -2.0 * kPi,
                                3.0 * kPi, 1e-300, 7.5, -7.5, 1e6,       -1e6};
  for (const double a : {kPi, -kPi, 2.0 * kPi, -2.0 * kPi}) {
    angles.push_back(std::nextafter(a, kInf));
    angles.push_back(std::nextafter(a, -kInf));
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (int i = 0; i < 10000; ++i) angles.push_back(u(rng));
  for (const double a : angles) {
    const double want = std::remainder(a, 2.0 * kPi);
    EXPECT_EQ(std::bit_cast<uint64_t>(wrap_angle_rad(a)), std::bit_cast<uint64_t>(want)) << a;
  }
  // the bounds themselves are in range and kept; an angle just past one wraps to the other
  EXPECT_EQ(wrap_angle_rad(kPi), kPi);
  EXPECT_EQ(wrap_angle_rad(-kPi), -kPi);
  EXPECT_LT(wrap_angle_rad(std::nextafter(kPi, kInf)), -kPi + 1e-15);
  EXPECT_TRUE(std::isnan(wrap_angle_rad(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace hribench::sim
