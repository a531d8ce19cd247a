// Sensor coverage against geometry done by hand: six 30-degree cones on a 0.25 m rim.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "hribench/repro/coverage.h"

namespace hribench::repro {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Sensor 1 sits on the rim at 30 deg, its cone's lower edge leaves it at 30 - 15 = 15 deg.
// A disc of radius r centred at P is seen (from below that edge) while the distance from P
// to the edge line, on the outer side, is at most r. With the person's centre on the circle
// rho = 0.25 + D + r, the gap centred on bearing 0 (between sensors 6 and 1) is closed by
// the bearing where that distance is exactly r; by symmetry the gap is twice that bearing.
double hand_gap_half_width_deg(double clearance_m, double r_m) {
  const double rho = 0.25 + clearance_m + r_m;
  const double sx = 0.25 * std::cos(30 * kDeg), sy = 0.25 * std::sin(30 * kDeg);
  const double ux = std::cos(15 * kDeg), uy = std::sin(15 * kDeg);
  // distance of P(theta) below the edge line: (P - S) x u
  auto below = [&](double theta) {
    return (rho * std::cos(theta) - sx) * uy - (rho * std::sin(theta) - sy) * ux;
  };
  double lo = 0.0, hi = 30 * kDeg;  // below(0) > r (unseen), below(30 deg) < 0 (seen)
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (below(mid) > r_m ? lo : hi) = mid;
  }
  return lo / kDeg;
}

class Coverage : public ::testing::Test {
 protected:
  SensorCoverage cov{sim::PlatformSpec{}, sim::SonarSpec{}, 0.2};
};

TEST_F(Coverage, OnEverySensorAxisThePersonIsSeenByThatSensor) {
  for (int k = 0; k < controller::kNumSensors; ++k) {
    const unsigned mask = cov.seen_by(controller::kSensorBearingDeg[k], 0.5);
    EXPECT_TRUE(mask & (1u << k)) << "sensor " << k + 1;
    EXPECT_EQ(cov.count(controller::kSensorBearingDeg[k], 0.5), 1) << "sensor " << k + 1;
  }
}

TEST_F(Coverage, StraightAheadAtTheSafeDistanceNobodySeesThePerson) {
  // bearing 0 is 30 deg off the axes of sensors 1 and 6; at 0.5 m clearance the person's
  // centre is 0.744 m from sensor 1, at 39.7 deg off its axis, and subtends
  // asin(0.2 / 0.744) = 15.6 deg: 39.7 - 15.6 = 24.1 deg > the 15 deg half cone
  EXPECT_EQ(cov.seen_by(0.0, 0.5), 0u);
  for (double b : {60.0, 120.0, 180.0, 240.0, 300.0}) EXPECT_EQ(cov.seen_by(b, 0.5), 0u) << b;
}

TEST_F(Coverage, GapEdgesMatchTheHandGeometry) {
  for (double d : {0.1, 0.3, 0.5, 1.0}) {
    const double half = hand_gap_half_width_deg(d, 0.2);
    const CoverageRing ring = cov.ring(d);
    ASSERT_EQ(ring.gaps.size(), 6u) << d;
    EXPECT_NEAR(ring.largest_gap_deg, 2.0 * half, 1e-3) << d;
    EXPECT_NEAR(ring.covered_fraction, 1.0 - 6.0 * 2.0 * half / 360.0, 1e-5) << d;
    // just inside the gap edge unseen, just outside seen
    EXPECT_EQ(cov.seen_by(half - 0.01, d), 0u) << d;
    EXPECT_EQ(cov.seen_by(half + 0.01, d), 1u) << d;  // sensor 1 only
  }
  // 0.5 m: half width 6.81 deg, gap 13.62 deg, 77.3 % of bearings seen
  EXPECT_NEAR(hand_gap_half_width_deg(0.5, 0.2), 6.8123, 1e-3);
}

TEST_F(Coverage, CloseInEveryBearingIsSeenAndFarOutTheGapsWiden) {
  EXPECT_DOUBLE_EQ(cov.ring(0.0).covered_fraction, 1.0);
  EXPECT_GT(cov.ring(0.5).largest_gap_deg, cov.ring(0.3).largest_gap_deg);
  EXPECT_GT(cov.ring(1.0).largest_gap_deg, cov.ring(0.5).largest_gap_deg);
  // beyond the 4 m range nobody is seen anywhere
  EXPECT_DOUBLE_EQ(cov.ring(4.2, 1.0).covered_fraction, 0.0);
  EXPECT_DOUBLE_EQ(cov.ring(4.2, 1.0).largest_gap_deg, 360.0);
}

TEST_F(Coverage, UsesTheSimulatorsSonarSettings) {
  // a wider cone closes the gap at 0.5 m: with 60 deg cones the six sensors cover the circle
  sim::SonarSpec wide;
  wide.cone_deg = 60.0;
  SensorCoverage w{sim::PlatformSpec{}, wide, 0.2};
  EXPECT_DOUBLE_EQ(w.ring(0.5).covered_fraction, 1.0);
  // a thinner person falls through wider gaps
  SensorCoverage thin{sim::PlatformSpec{}, sim::SonarSpec{}, 0.1};
  EXPECT_GT(thin.ring(0.5).largest_gap_deg, cov.ring(0.5).largest_gap_deg);
}

TEST_F(Coverage, JsonCarriesTheRequiredKeys) {
  const CoverageRing ring = cov.ring(0.5);
  const auto j = coverage_json(cov, ring);
  EXPECT_DOUBLE_EQ(j["covered_fraction"].get<double>(), ring.covered_fraction);
  EXPECT_DOUBLE_EQ(j["largest_gap_deg"].get<double>(), ring.largest_gap_deg);
  EXPECT_EQ(j["gaps"].size(), 6u);
  EXPECT_DOUBLE_EQ(j["clearance_m"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["radius_m"].get<double>(), 0.2);
}

}  // namespace
}  // namespace hribench::repro
