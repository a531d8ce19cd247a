#include "hribench/sim/exact_round.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace hribench::sim {
namespace {

void expect_as_llround(double x) {
  EXPECT_EQ(llround_exact(x), std::llround(x)) << std::hexfloat << x;
}

TEST(ExactRound, HalvesGoAwayFromZero) {
  EXPECT_EQ(llround_exact(0.5), 1);
  EXPECT_EQ(llround_exact(-0.5), -1);
  EXPECT_EQ(llround_exact(2.5), 3);
  EXPECT_EQ(llround_exact(-2.5), -3);
  EXPECT_EQ(llround_exact(1e6 + 0.5), 1000001);
}

TEST(ExactRound, MatchesLlroundAtEdges) {
  std::vector<double> xs = {0.0,
                            -0.0,
                            0.49999999999999994,
                            -0.49999999999999994,
                            std::numeric_limits<double>::denorm_min(),
                            -std::numeric_limits<double>::denorm_min(),
                            1e-300,
                            -1e-300};
  for (double whole = 0.0; whole < 70.0; whole += 1.0) {
    for (double base : {whole, 1e6 + whole, 0x1p40 + whole, 0x1p51 - whole - 1.0}) {
      for (double sign : {1.0, -1.0}) {
        const double half = sign * (base + 0.5);
        xs.push_back(half);
        xs.push_back(std::nextafter(half, 0.0));         // just below the half in magnitude
        xs.push_back(std::nextafter(half, 2.0 * half));  // just above
        xs.push_back(sign * base);
        xs.push_back(std::nextafter(sign * base, 0.0));
        xs.push_back(std::nextafter(sign * base, 2.0 * sign * base + sign));
      }
    }
  }
  // around 2^52, where the fraction vanishes and the inline path hands over
  for (double x : {0x1p52, 0x1p52 - 0.5, 0x1p52 + 1.0, 0x1p53, 0x1p62, 4.5e15}) {
    for (double sign : {1.0, -1.0}) {
      xs.push_back(sign * x);
      xs.push_back(std::nextafter(sign * x, 0.0));
      xs.push_back(std::nextafter(sign * x, 2.0 * sign * x));
    }
  }
  for (double x : xs) expect_as_llround(x);
}

TEST(ExactRound, MatchesLlroundOnRandomValues) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 60));
    expect_as_llround(unit(rng) * scale);
  }
}

TEST(ExactRound, HandsLargeValuesToLlround) {
  EXPECT_EQ(llround_exact(0x1p60), std::llround(0x1p60));
  EXPECT_EQ(llround_exact(-0x1p62), std::llround(-0x1p62));
}

}  // namespace
}  // namespace hribench::sim
