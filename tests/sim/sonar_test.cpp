// HC-SR04 geometry and physics.
#include "hribench/sim/sonar.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "hribench/controller/board.h"
#include "hribench/sim/world.h"

namespace hribench::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Beam kBeam{{0.0, 0.0}, 0.0, 15.0 * kDeg};

TEST(Sonar, DiscOnTheAxisReadsCentreDistanceLessRadius) {
  EXPECT_NEAR(*range_to_disc(kBeam, {1.0, 0.0}, 0.2), 0.8, 1e-12);
}

TEST(Sonar, DiscJustInsideAndJustOutsideTheConeEdge) {
  // a disc of radius r at distance d is seen while its edge is inside the 15 deg half
  // angle: the centre may sit at most asin(r / d) beyond it
  const double d = 1.0, r = 0.2, beyond = std::asin(r / d);
  const double inside = 15.0 * kDeg + beyond - 0.5 * kDeg;
  const double outside = 15.0 * kDeg + beyond + 0.5 * kDeg;
  EXPECT_TRUE(range_to_disc(kBeam, d * unit(inside), r).has_value());
  EXPECT_FALSE(range_to_disc(kBeam, d * unit(outside), r).has_value());
  // a point-like target: the cone edge itself
  EXPECT_TRUE(range_to_disc(kBeam, d * unit(14.9 * kDeg), 1e-6).has_value());
  EXPECT_FALSE(range_to_disc(kBeam, d * unit(15.1 * kDeg), 1e-6).has_value());
}

TEST(Sonar, DiscSeenOnlyAtTheEdgeReadsWhereTheEdgeRayEntersIt) {
  // centre at 20 deg, 1 m, r 0.2: the 15 deg ray enters the disc at
  // along - sqrt(r^2 - perp^2), along = cos 5 deg, perp = sin 5 deg
  const double along = std::cos(5 * kDeg), perp = std::sin(5 * kDeg);
  const double expect = along - std::sqrt(0.04 - perp * perp);
  EXPECT_NEAR(*range_to_disc(kBeam, unit(20 * kDeg), 0.2), expect, 1e-12);
}

TEST(Sonar, DiscBehindIsNotSeen) {
  EXPECT_FALSE(range_to_disc(kBeam, {-1.0, 0.0}, 0.2));
}

TEST(Sonar, BoxAcrossTheBeamReadsItsNearFace) {
  const Box wall{{2.0, -3.0}, {2.1, 3.0}};
  EXPECT_NEAR(*range_to_box(kBeam, wall), 2.0, 1e-12);
}

TEST(Sonar, BoxCornerInsideTheCone) {
  // a box whose corner (1, 0.2) is at 11.3 deg: nearest point is that corner
  const Box b{{1.0, 0.2}, {2.0, 1.0}};
  EXPECT_NEAR(*range_to_box(kBeam, b), std::hypot(1.0, 0.2), 1e-12);
  // a box whose lowest bearing is atan(0.5 / 1.0) = 26.6 deg is out of the cone
  const Box far_side{{0.5, 0.5}, {1.0, 1.0}};
  EXPECT_FALSE(range_to_box(kBeam, far_side));
}

TEST(Sonar, BoxBesideTheConeStillSeenThroughTheEdgeRay) {
  // the nearest point of this box is at 45 deg, but the box reaches into the cone further out
  const Box b{{0.5, 0.5}, {3.0, 0.6}};
  // the 15 deg ray y = x tan15 meets y = 0.5 at x = 0.5 / tan 15
  const double x = 0.5 / std::tan(15 * kDeg);
  EXPECT_NEAR(*range_to_box(kBeam, b), std::hypot(x, 0.5), 1e-9);
}

TEST(Sonar, SpeedOfSoundAtTwentyDegrees) {
  EXPECT_NEAR(speed_of_sound_mps(20.0), 343.2, 0.05);
  EXPECT_NEAR(speed_of_sound_mps(0.0), 331.3, 1e-12);
}

TEST(Sonar, GivenDirectionsGiveTheSameRangeToTheBit) {
  // the directions a ping works out once (beam_directions) against range_to_disc's own:
  // discs on the axis, near the edges (seen only through an edge ray) and outside
  const Beam beam{{0.3, -0.1}, 1.1, 15.0 * kDeg};
  const BeamDirections dirs = beam_directions(beam);
  int seen = 0;
  for (int i = 0; i < 72; ++i) {
    for (const double d : {0.5, 1.3}) {
      const Vec2 c = beam.origin + d * unit(beam.heading_rad + (i - 36) * kDeg);
      const auto plain = range_to_disc(beam, c, 0.2), given = range_to_disc(beam, dirs, c, 0.2);
      ASSERT_EQ(plain.has_value(), given.has_value()) << i;
      if (plain) {
        EXPECT_EQ(*plain, *given) << i;
        ++seen;
      }
    }
  }
  EXPECT_GT(seen, 20);
}

// A world with a robot at the origin and people placed in front of sensor 1 (30 deg).
struct SonarWorld : ::testing::Test {
  WorldModel model;
  Vec2 in_front_of_sensor1(double range_m, double r) {
    return (0.25 + range_m + r) * unit(30 * kDeg);
  }
  void add_person(const Vec2& at, double r) {
    HumanSpec h;
    h.start = at;
    h.radius_m = r;
    model.humans.emplace_back(h);
  }
};

TEST_F(SonarWorld, EchoTimeIsTheRoundTripAtTheSpeedOfSound) {
  add_person(in_front_of_sensor1(1.0, 0.2), 0.2);
  WorldState s = make_state(model, 1);
  const Ping p = ping(model, s, 0);
  ASSERT_TRUE(p.range_m);
  EXPECT_NEAR(*p.range_m, 1.0, 0.0015);                                  // 0.3 cm resolution
  EXPECT_NEAR(static_cast<double>(p.echo_us), 2.0 / 343.2 * 1e6, 10.0);  // ~5828 us
  EXPECT_EQ(p.duration_us, 210 + p.echo_us);
  // the controller's integer conversion agrees within a millimetre
  EXPECT_NEAR(controller::echo_to_range_mm(static_cast<uint32_t>(p.echo_us)), 1000, 2);
}

TEST_F(SonarWorld, NearestOfTwoPeopleWins) {
  add_person(in_front_of_sensor1(1.5, 0.2), 0.2);
  add_person(in_front_of_sensor1(0.7, 0.2), 0.2);
  WorldState s = make_state(model, 1);
  EXPECT_NEAR(*ping(model, s, 0).range_m, 0.7, 0.0015);
}

TEST_F(SonarWorld, BeyondFourMetresThereIsNoEchoAndTheModuleHoldsThirtyEightMilliseconds) {
  add_person(in_front_of_sensor1(4.05, 0.2), 0.2);
  WorldState s = make_state(model, 1);
  const Ping p = ping(model, s, 0);
  EXPECT_FALSE(p.range_m);
  EXPECT_EQ(p.echo_us, 38000);
  EXPECT_EQ(controller::echo_to_range_mm(38000), 0);
}

TEST_F(SonarWorld, APingAfterTheRobotTurnedSeesWhereTheNewHeadingLooks) {
  // the beams' directions are memoised per sensor: a ping after the heading changed must
  // read what a fresh state at that heading reads, and sensor 1 no longer sees the person
  add_person(in_front_of_sensor1(1.0, 0.2), 0.2);
  WorldState s = make_state(model, 1);
  ASSERT_TRUE(ping(model, s, 0).range_m);
  s.heading_rad = 40 * kDeg;
  WorldState fresh = make_state(model, 1);
  fresh.heading_rad = 40 * kDeg;
  (void)ping(model, fresh, 0);  // the same draws taken
  for (int k = 0; k < 6; ++k) {
    const Ping a = ping(model, s, k), b = ping(model, fresh, k);
    EXPECT_EQ(a.range_m, b.range_m) << "sensor " << k + 1;
    EXPECT_EQ(a.human_range_m, b.human_range_m) << "sensor " << k + 1;
  }
  EXPECT_FALSE(ping(model, s, 0).range_m);
}

TEST_F(SonarWorld, OtherSensorsDoNotSeeAPersonInFrontOfSensorOne) {
  add_person(in_front_of_sensor1(0.4, 0.2), 0.2);
  WorldState s = make_state(model, 1);
  for (int k = 1; k < 6; ++k) EXPECT_FALSE(ping(model, s, k).range_m) << "sensor " << k + 1;
}

TEST_F(SonarWorld, DropoutOneHearsNothingAndNoiseIsSeeded) {
  add_person(in_front_of_sensor1(1.0, 0.2), 0.2);
  model.sonar.dropout_prob = 1.0;
  WorldState s = make_state(model, 1);
  EXPECT_FALSE(ping(model, s, 0).range_m);
  model.sonar.dropout_prob = 0.0;
  model.sonar.noise_sd_m = 0.05;
  WorldState a = make_state(model, 7), b = make_state(model, 7), c = make_state(model, 8);
  double spread = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double ra = *ping(model, a, 0).range_m;
    EXPECT_EQ(ra, *ping(model, b, 0).range_m);
    spread += std::abs(ra - *ping(model, c, 0).range_m);
  }
  EXPECT_GT(spread, 0.1);
}

TEST(Sonar, APingsNearestTargetIsTheLeastOverEveryPersonAndBoxToTheBit) {
  // a ping passes over a box farther from the sensor than the nearest echo it has: its true
  // range must still be the least of every person's and every box's range in the cone,
  // worked out here one by one, with the robot anywhere among people and boxes
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int passed_over = 0, from_a_box = 0;
  for (int i = 0; i < 500; ++i) {
    WorldModel model;
    const int people = static_cast<int>(rng() % 4), boxes = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < people; ++k) {
      HumanSpec h;
      h.start = {-3.0 + 6.0 * u(rng), -3.0 + 6.0 * u(rng)};
      model.humans.emplace_back(h);
    }
    for (int k = 0; k < boxes; ++k) {
      const Vec2 lo(-4.0 + 7.0 * u(rng), -4.0 + 7.0 * u(rng));
      model.obstacles.push_back({lo, lo + Vec2(0.1 + 1.5 * u(rng), 0.1 + 1.5 * u(rng))});
    }
    WorldState s = make_state(model, 1);
    s.heading_rad = 2.0 * std::numbers::pi * u(rng);
    for (int k = 0; k < 6; ++k) {
      const Beam beam = sensor_beam(model, s, k);
      std::optional<double> least;
      const auto take = [&least](std::optional<double> r) {
        if (r && (!least || *r < *least)) least = r;
      };
      for (size_t h = 0; h < model.humans.size(); ++h) {
        take(range_to_disc(beam, s.humans[h], model.humans[h].radius_m()));
      }
      const std::optional<double> people_least = least;
      for (const Box& box : model.obstacles) {
        if (people_least && distance_to_box(box, beam.origin) > *people_least) ++passed_over;
        take(range_to_box(beam, box));
      }
      if (least != people_least) ++from_a_box;
      const Ping p = ping(model, s, k);
      ASSERT_EQ(p.true_range_m.has_value(), least.has_value()) << i << " sensor " << k;
      if (least) EXPECT_EQ(*p.true_range_m, *least) << i << " sensor " << k;
    }
  }
  EXPECT_GT(passed_over, 100);  // many boxes lay behind a nearer person
  EXPECT_GT(from_a_box, 100);   // and many echoes came from a box
}

}  // namespace
}  // namespace hribench::sim
