// ISO/TS 15066 speed and separation monitoring (core/ssm.h): S_p worked by hand, the
// metrics it gives a run, the `ssm:` scenario section, and the docs' table of safe
// distances, generated here from the platform's constants and a measured loop period.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hribench/core/metrics.h"
#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/core/ssm.h"
#include "hribench/sim/world.h"
#include "test_support.h"

namespace hribench::core {
namespace {

using ::testing::HasSubstr;

constexpr double kEps = 1e-9;
const double kTan15 = std::tan(15.0 * M_PI / 180.0);  // 0.2679491924

// A spec with every added term set: T_r + 0.1 s, T_s + 0.05 s, C = 0.85 m, Z_r = 0.02 m.
SsmSpec spec_with_added_terms() {
  SsmSpec spec;
  spec.added_reaction_time_s = 0.1;
  spec.added_stopping_time_s = 0.05;
  spec.intrusion_distance_m = 0.85;
  spec.position_uncertainty_m = 0.02;
  return spec;
}

TEST(Ssm, TermsOfAHandWorkedCase) {
  // robot driving toward the person at 0.2 m/s, T_r 0.2 s measured, a motor that spins
  // down with tau 0.1 s, the person 1.0 m from the ring:
  //   S_h = 1.6 (0.2 + 0.1) = 0.48   S_r = 0.2 * 0.2 = 0.04   S_s = 0.2 * 0.1 = 0.02
  //   Z_d = 0.003 + 1.0 tan 15 deg = 0.2709492   C = Z_r = 0
  //   with 2.0 m/s first: 0.6 + 0.04 + 0.02 + 0.2709 = 0.93 > 0.5, so 1.6 m/s:
  //   S_p = 0.48 + 0.04 + 0.02 + 0.2709492 = 0.8109492
  sim::PlatformSpec platform;
  platform.spin_down_tau_s = 0.1;
  const SsmModel m(SsmSpec{}, platform, sim::SonarSpec{});
  const SsmTerms t = m.at(0.2, 0.2, 1.0);
  EXPECT_DOUBLE_EQ(t.human_speed_mps, 1.6);
  EXPECT_NEAR(t.s_h_m, 0.48, kEps);
  EXPECT_NEAR(t.s_r_m, 0.04, kEps);
  EXPECT_NEAR(t.s_s_m, 0.02, kEps);
  EXPECT_NEAR(t.z_d_m, 0.003 + kTan15, kEps);
  EXPECT_EQ(t.c_m, 0.0);
  EXPECT_EQ(t.z_r_m, 0.0);
  EXPECT_NEAR(t.total_m, 0.54 + 0.003 + kTan15, kEps);
}

TEST(Ssm, TheNearSpeedHoldsWhileItGivesAtMostHalfAMetre) {
  // robot standing, T_r 0.2 s, tau 0 (the L293D brakes at once), person 0.3 m away:
  //   2.0 * 0.2 + 0.003 + 0.3 tan 15 = 0.4833848 <= 0.5: that is S_p
  const SsmModel m(SsmSpec{}, sim::PlatformSpec{}, sim::SonarSpec{});
  const SsmTerms near = m.at(0.0, 0.2, 0.3);
  EXPECT_DOUBLE_EQ(near.human_speed_mps, 2.0);
  EXPECT_NEAR(near.total_m, 0.403 + 0.3 * kTan15, kEps);
  // T_r 0.22 s: 2.0 gives 0.5233848 > 0.5, 1.6 gives 0.4353848: ISO 13855's floor of 0.5
  const SsmTerms floor = m.at(0.0, 0.22, 0.3);
  EXPECT_DOUBLE_EQ(floor.human_speed_mps, 1.6);
  EXPECT_DOUBLE_EQ(floor.total_m, 0.5);
  // the added times and the constant terms add in
  const SsmTerms more =
      SsmModel(spec_with_added_terms(), sim::PlatformSpec{}, sim::SonarSpec{}).at(0.1, 0.2, 1.0);
  // 1.6 (0.3 + 0.05) + 0.1 * 0.3 + 0.1 * 0.05 + 0.85 + 0.003 + tan 15 + 0.02
  EXPECT_NEAR(more.total_m, 0.56 + 0.03 + 0.005 + 0.85 + 0.003 + kTan15 + 0.02, kEps);
}

TEST(Ssm, TotalAloneIsTheTermsTotalToTheBit) {
  // total_m repeats at()'s sum inline for the hot path; the adaptive step's fidelity to the
  // reference relies on the two giving the same bits, on both sides of the near-speed switch
  // and the 0.5 m floor, with a robot backing away (negative speed) and a negative range
  int compared = 0;
  for (const SsmSpec& spec : {SsmSpec{}, spec_with_added_terms()}) {
    const SsmModel m(spec, sim::PlatformSpec{}, sim::SonarSpec{});
    for (double v_mps : {-0.2, 0.0, 0.05, 0.137, 0.3}) {
      for (double t_r_s : {0.0, 0.1, 0.2, 0.21, 0.22, 0.35}) {
        for (double range_m : {-0.1, 0.0, 0.3, 0.77, 2.5}) {
          EXPECT_EQ(m.total_m(v_mps, t_r_s, range_m), m.at(v_mps, t_r_s, range_m).total_m)
              << "v " << v_mps << " T_r " << t_r_s << " range " << range_m;
          ++compared;
        }
      }
    }
  }
  EXPECT_EQ(compared, 300);
}

TEST(Ssm, TheHeadGivesTheTermsTotalToTheBit) {
  // total_m(head(T_r), v, r) takes S_h, and for a robot not moving toward the person the sum
  // up to C, from the head: the bits must be at()'s for any speed (+0, -0, backing away, NaN),
  // reaction time and range, on both sides of the near-speed switch and the 0.5 m floor
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> speed(-0.3, 0.6), period(0.0, 0.5), range(-0.2, 4.0);
  int near = 0, walking = 0, floor = 0;
  for (const SsmSpec& spec : {SsmSpec{}, spec_with_added_terms()}) {
    const SsmModel m(spec, sim::PlatformSpec{}, sim::SonarSpec{});
    for (int i = 0; i < 20'000; ++i) {
      double v_mps = speed(rng);
      if (i % 4 == 0) v_mps = i % 8 == 0 ? 0.0 : -0.0;
      if (i % 1000 == 1) v_mps = std::numeric_limits<double>::quiet_NaN();
      const double t_r_s = period(rng), range_m = range(rng);
      const SsmTerms terms = m.at(v_mps, t_r_s, range_m);
      const double total_m = m.total_m(m.head(t_r_s), v_mps, range_m);
      ASSERT_EQ(std::bit_cast<uint64_t>(total_m), std::bit_cast<uint64_t>(terms.total_m))
          << "v " << v_mps << " T_r " << t_r_s << " range " << range_m;
      if (terms.total_m == spec.near_distance_m) {
        ++floor;
      } else if (terms.human_speed_mps == spec.human_speed_near_mps) {
        ++near;
      } else {
        ++walking;
      }
    }
  }
  // every branch was taken
  EXPECT_GT(near, 100);
  EXPECT_GT(walking, 100);
  EXPECT_GT(floor, 100);
}

TEST(Ssm, SelfConsistentSeparationIsTheFixedPoint) {
  const SsmModel m(SsmSpec{}, sim::PlatformSpec{}, sim::SonarSpec{});
  const double s = m.self_consistent_m(0.2, 0.25);
  EXPECT_NEAR(m.at(0.2, 0.25, s).total_m, s, 1e-12);
  // (1.6 * 0.25 + 0.2 * 0.25 + 0.003) / (1 - tan 15)
  EXPECT_NEAR(s, 0.453 / (1.0 - kTan15), kEps);
}

// A Metrics of one standing person at centre distance x_m from a standing robot, fed ten
// 0.1 s steps after one 0.2 s loop pass.
Summary standing_at(double x_m) {
  sim::WorldModel model;
  sim::HumanSpec h;
  h.start = {x_m, 0.0};
  model.humans.emplace_back(h);
  sim::WorldState state = sim::make_state(model, 1);
  Metrics m(model, 0.5);
  m.on_loop(200'000);
  for (int k = 1; k <= 10; ++k) {
    state.t_us = k * 100'000;
    m.on_step(state, 100'000);
  }
  return m.finish(state);
}

TEST(Ssm, MarginAndViolationTimeOfAStandingPerson) {
  // clearance 1.0: S_p 0.32 + 0.003 + tan 15 = 0.5909492 (1.6 m/s), margin 0.4090508
  const Summary far = standing_at(1.45);
  EXPECT_NEAR(far.min_ssm_margin_m, 1.0 - (0.323 + kTan15), kEps);
  EXPECT_EQ(far.ssm_violation_time_s, 0.0);
  EXPECT_DOUBLE_EQ(far.ssm_reaction_time_s, 0.2);
  // clearance 0.3: S_p 0.4833848 (2.0 m/s, under 0.5), margin -0.1833848 the whole second
  const Summary close = standing_at(0.75);
  EXPECT_NEAR(close.min_ssm_margin_m, 0.3 - (0.403 + 0.3 * kTan15), kEps);
  EXPECT_NEAR(close.ssm_violation_time_s, 1.0, kEps);
}

TEST(Ssm, BeforeTheFirstLoopPassTheReactionTimeIsTheTimeSoFar) {
  sim::WorldModel model;
  model.humans.emplace_back(sim::HumanSpec{});
  Metrics m(model, 0.5);
  EXPECT_DOUBLE_EQ(m.reaction_time_s(150'000), 0.15);
  // the separation margin follows T_r as it grows with the clock, then as the longest pass
  const SsmModel ssm(SsmSpec{}, model.platform, model.sonar);
  const auto margin_m = [&ssm](double t_r_s) { return 1.0 - ssm.at(0.1, t_r_s, 1.0).total_m; };
  EXPECT_EQ(m.separation_margin_m(1.0, 0.1, 150'000), margin_m(0.15));
  EXPECT_EQ(m.separation_margin_m(1.0, 0.1, 250'000), margin_m(0.25));
  m.on_loop(180'000);
  EXPECT_EQ(m.separation_margin_m(1.0, 0.1, 250'000), margin_m(0.18));
  m.on_loop(120'000);
  EXPECT_EQ(m.separation_margin_m(1.0, 0.1, 300'000), margin_m(0.18));
  m.on_loop(210'000);
  EXPECT_EQ(m.separation_margin_m(1.0, 0.1, 300'000), margin_m(0.21));
}

TEST(Ssm, TheStepsMarginIsTheLeastOverEveryPersonToTheBit) {
  // Metrics passes over people whose clearance is too far above the nearest's for their
  // margin to be the least: the step's margin must still be the least over all of them,
  // worked out here person by person, with the robot standing and moving (up to about 2 m/s,
  // a speed that makes the pass-over band wide), people at every distance, some in contact
  sim::WorldModel model;
  for (int i = 0; i < 5; ++i) model.humans.emplace_back(sim::HumanSpec{});
  sim::WorldState state = sim::make_state(model, 1);
  Metrics m(model, 0.5);
  m.on_loop(150'000);
  const SsmModel ssm(SsmSpec{}, model.platform, model.sonar);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> at(-3.0, 3.0), move(-0.0015, 0.0015);
  int passed_over = 0;  // people beyond the step's pass-over band
  for (int k = 1; k <= 5000; ++k) {
    const sim::Vec2 from = state.position;
    if (k % 3 != 0) state.position += sim::Vec2(move(rng), move(rng));
    for (sim::Vec2& p : state.humans)
      p = k % 50 == 0 ? state.position : sim::Vec2(at(rng), at(rng));
    state.t_us = k * 1000;
    m.on_step(state, 1000);
    // as Metrics takes them: the step's seconds as 1000 * 1e-6, the velocity times its inverse
    const double dt_s = 1000.0 * 1e-6, t_r_s = 150'000.0 * 1e-6;
    const sim::Vec2 robot_v = (state.position - from) * (1.0 / dt_s);
    double least_m = std::numeric_limits<double>::infinity(), nearest_m = least_m;
    for (size_t h = 0; h < state.humans.size(); ++h) {
      const auto [edge_m, u] = sim::person_from_base(model, state, h);
      least_m = std::min(least_m, edge_m - ssm.at(robot_v.dot(u), t_r_s, edge_m).total_m);
      nearest_m = std::min(nearest_m, edge_m);
    }
    ASSERT_EQ(m.ssm_margin_m(), least_m) << "step " << k;
    for (size_t h = 0; h < state.humans.size(); ++h) {
      const double edge_m = sim::person_from_base(model, state, h).edge_m;
      passed_over +=
          edge_m > nearest_m + (robot_v.norm() * (t_r_s + model.platform.spin_down_tau_s) + 1e-9) /
                                   (1.0 - kTan15);
    }
  }
  // the inputs put many people beyond the band Metrics works out for the step, so the
  // equality above was asked of steps with people passed over
  EXPECT_GT(passed_over, 5000);
}

// --- the ssm: section ------------------------------------------------------------------

constexpr const char* kScenario = R"(name: ssm-check        # 1
duration_s: 5            # 2
robot:                   # 3
  start: [0, 0]          # 4
  algorithm: arm-first   # 5
humans:                  # 6
  - start: [2, 0]        # 7
ssm:                     # 8
  human_speed_mps: 1.2   # 9
  intrusion_distance_m: 0.85  # 10
)";

std::string with(const std::string& from, const std::string& to) {
  std::string text = kScenario;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(SsmYaml, ReadsTheSectionAndDefaultsTheRest) {
  const Scenario s = parse_scenario_text(kScenario, "x.yaml");
  EXPECT_EQ(s.ssm.human_speed_mps, 1.2);
  EXPECT_EQ(s.ssm.intrusion_distance_m, 0.85);
  EXPECT_EQ(s.ssm.human_speed_near_mps, 2.0);
  EXPECT_EQ(s.ssm.near_distance_m, 0.5);
  // every key written back reads back to the same section
  EXPECT_TRUE(parse_scenario_text(scenario_to_yaml_text(s), "y.yaml").ssm == s.ssm);
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario_text(text, "x.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SsmYaml, BadValuesAreErrorsAtTheirLineAndColumn) {
  EXPECT_THAT(error_of(with("human_speed_mps: 1.2", "human_speed_mps: 0")),
              HasSubstr("x.yaml:9:20: human_speed_mps must be > 0, got 0"));
  EXPECT_THAT(error_of(with("intrusion_distance_m: 0.85", "intrusion_distance_m: -1")),
              HasSubstr("x.yaml:10:25: intrusion_distance_m must be >= 0, got -1"));
  EXPECT_THAT(error_of(with("human_speed_mps: 1.2", "human_speed_mps: fast")),
              HasSubstr("x.yaml:9:20: human_speed_mps must be a number"));
  EXPECT_THAT(error_of(with("human_speed_mps: 1.2", "human_sped_mps: 1.2")),
              HasSubstr("x.yaml:9:3: unknown key 'human_sped_mps' in ssm"));
  EXPECT_THAT(error_of(with("human_speed_mps: 1.2", "human_speed_mps: 1.2\n  near_distance_m: 11")),
              HasSubstr("x.yaml:10:20: near_distance_m must be <= 10, got 11"));
  EXPECT_THAT(error_of(with("ssm:                     # 8\n  human_speed_mps: 1.2   # 9\n"
                            "  intrusion_distance_m: 0.85  # 10\n",
                            "ssm: 3\n")),
              HasSubstr("x.yaml:8:6: ssm must be a map"));
}

// --- the docs' table ---------------------------------------------------------------------

/// The loop period of the paper's platform with nobody inside the safe distance, s: the
/// longest pass of a native run with one person standing 2 m ahead.
double measured_sweep_period_s() {
  const Scenario s = parse_scenario_text(R"(name: sweep-period
duration_s: 5
robot:
  start: [0, 0]
  algorithm: arm-first
humans:
  - start: [2.0, 0.0]
)",
                                         "sweep-period");
  return run_native(s, false).summary.ssm_reaction_time_s;
}

/// docs/ssm.md's table: S_p on the paper's platform for a person walking at v_h, as
/// self-consistent separations (the range is the separation).
std::string safe_distance_table() {
  const Scenario paper = parse_scenario_text(R"(name: p
duration_s: 1
robot: {start: [0, 0], algorithm: arm-first}
humans: [{start: [2, 0]}]
)",
                                             "p");
  const double t_r = measured_sweep_period_s();
  const double v_top = paper.platform.top_speed_mps;
  std::string out = fmt::format(
      "| person walks at | S_p, robot standing | S_p, robot at {:.3f} m/s toward | same, with "
      "C = 0.85 m | paper |\n|---|---|---|---|---|\n",
      v_top);
  const auto row = [&](const std::string& label, const SsmSpec& spec) {
    SsmSpec reach = spec;
    reach.intrusion_distance_m = 0.85;
    const SsmModel m(spec, paper.platform, paper.sensors);
    const SsmModel r(reach, paper.platform, paper.sensors);
    out += fmt::format("| {} | {:.2f} m | {:.2f} m | {:.2f} m | 0.50 m |\n", label,
                       m.self_consistent_m(0.0, t_r), m.self_consistent_m(v_top, t_r),
                       r.self_consistent_m(v_top, t_r));
  };
  for (double v : {0.25, 0.5, 1.0, 1.6, 2.0}) {
    SsmSpec one;
    one.human_speed_mps = one.human_speed_near_mps = v;
    one.near_distance_m = 0.0;  // the one speed, no floor
    row(fmt::format("{:.2f} m/s", v), one);
  }
  row("ISO 13855 (2.0 m/s, 1.6 m/s beyond 0.5 m)", SsmSpec{});
  return fmt::format(
             "T_r = {:.3f} s (measured: the longest loop pass with nobody inside the "
             "safe distance)\n\n",
             t_r) +
         out;
}

TEST(SsmDocs, TheTableOfSafeDistancesIsTheOneThisCodeGives) {
  const std::string table = safe_distance_table();
  const auto docs = test_support::source_dir() / "docs/ssm.md";
  std::ifstream in(docs);
  ASSERT_TRUE(in) << "cannot open " << docs;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_THAT(text.str(), HasSubstr(table)) << "docs/ssm.md should hold:\n" << table;
}

}  // namespace
}  // namespace hribench::core
