// Sweep files: grid sizes, seeds, paths into the scenario, drawn values, and errors that
// name the sweep file's line and column.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/sweep/expansion.h"
#include "hribench/sweep/stats.h"
#include "test_support.h"

namespace hribench::sweep {
namespace {

using ::testing::HasSubstr;

std::filesystem::path sweeps_dir() {
  return test_support::source_dir() / "sweeps";
}

Sweep parse(const std::string& text) {
  return parse_sweep(YAML::Load(text), "test.yaml", sweeps_dir());
}

/// The ScenarioError that parsing and expanding `text` throws.
core::ScenarioError error_of(const std::string& text) {
  try {
    expand_sweep(parse(text));
  } catch (const core::ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return core::ScenarioError("", 0, 0, "");
}

const char* kHeader =
    "name: t\n"
    "base: ../scenarios/paper-s1.yaml\n"
    "algorithms: [arm-first, base-first]\n"
    "runs_per_point: 3\n"
    "seed: 5\n";

TEST(SweepExpansion, GridIsTheProductOfItsAxesTimesRepetitionsTimesAlgorithms) {
  const Sweep s = parse(std::string(kHeader) +
                        "vary:\n"
                        "  humans[0].path[0].speed_mps: {grid: [0.1, 0.3, 0.6, 1.2]}\n"
                        "  robot.safe_distance_m: {grid: [0.4, 0.5]}\n"
                        "  sensors.dropout_prob: {uniform: [0.0, 0.1]}\n");
  EXPECT_EQ(s.num_points(), 8u);       // 4 x 2; uniform adds no axis
  EXPECT_EQ(s.num_replicates(), 24u);  // x 3 repetitions
  EXPECT_EQ(s.num_runs(), 48u);        // x 2 algorithms
  const auto reps = expand_sweep(s);
  ASSERT_EQ(reps.size(), 24u);
  // the first grid entry varies slowest: point 5 is speed index 2, distance index 1
  EXPECT_EQ(s.grid_indices(5), (std::vector<size_t>{2, 1, 0}));
  const Replicate& r = reps[5 * 3 + 2];
  EXPECT_EQ(r.point_id, 5u);
  EXPECT_EQ(r.repetition, 2u);
  EXPECT_DOUBLE_EQ(r.scenario.humans[0].path[0].speed_mps, 0.6);
  EXPECT_EQ(r.scenario.param("safe_distance_mm"), 500);
  EXPECT_EQ(r.values[0], "0.6");
  EXPECT_EQ(r.values[1], "0.5");
  // the rest of the scenario is the base's
  EXPECT_DOUBLE_EQ(r.scenario.humans[0].path[2].speed_mps, 0.25);
  EXPECT_EQ(r.scenario.duration_s, 20.0);
}

TEST(SweepExpansion, SeedsDeriveFromSweepSeedAndReplicateOnly) {
  const Sweep s =
      parse(std::string(kHeader) + "vary:\n  humans[0].path[0].speed_mps: {grid: [0.1, 0.3]}\n");
  const auto reps = expand_sweep(s);
  std::set<uint64_t> seeds;
  for (size_t i = 0; i < reps.size(); ++i) {
    EXPECT_EQ(reps[i].seed, derive_seed(5, i));
    EXPECT_EQ(reps[i].scenario.seed, reps[i].seed);
    seeds.insert(reps[i].seed);
  }
  EXPECT_EQ(seeds.size(), reps.size());  // every replicate its own stream
  // runs 2k and 2k+1 (the two algorithms) share replicate k, hence scenario and seed
  EXPECT_EQ(run_replicate(s, 6), 3u);
  EXPECT_EQ(run_replicate(s, 7), 3u);
  EXPECT_EQ(run_algorithm(s, 6), 0u);
  EXPECT_EQ(run_algorithm(s, 7), 1u);
  // another sweep seed, other run seeds
  const Sweep t = parse(
      "name: t\nbase: ../scenarios/paper-s1.yaml\nseed: 6\nruns_per_point: 3\n"
      "vary:\n  humans[0].path[0].speed_mps: {grid: [0.1, 0.3]}\n");
  EXPECT_NE(expand_sweep(t)[0].seed, reps[0].seed);
}

TEST(SweepExpansion, DrawnValuesStayInTheirRangeAndDifferPerRepetition) {
  const Sweep s = parse(
      "name: t\nbase: ../scenarios/paper-s1.yaml\nruns_per_point: 50\nseed: 5\n"
      "vary:\n"
      "  sensors.dropout_prob: {uniform: [0.02, 0.1]}\n"
      "  humans[0].start: {around: [2.0, 0.5], radius_m: 0.3}\n");
  const auto reps = expand_sweep(s);
  ASSERT_EQ(reps.size(), 50u);
  std::set<double> dropouts;
  for (const auto& r : reps) {
    const double p = r.scenario.sensors.dropout_prob;
    EXPECT_GE(p, 0.02);
    EXPECT_LT(p, 0.1);
    dropouts.insert(p);
    const double dx = r.scenario.humans[0].start.x() - 2.0;
    const double dy = r.scenario.humans[0].start.y() - 0.5;
    EXPECT_LE(std::hypot(dx, dy), 0.3 + 1e-12);
  }
  EXPECT_EQ(dropouts.size(), 50u);
  // the same sweep draws the same values again
  EXPECT_EQ(expand_sweep(s)[17].scenario, reps[17].scenario);
}

TEST(SweepExpansion, KeysTheBaseLeavesAtTheirDefaultCanBeVaried) {
  // paper-s1.yaml has no sensors: or platform: section
  const Sweep s = parse(std::string(kHeader) +
                        "vary:\n"
                        "  sensors.noise_sd_m: {grid: [0.0, 0.02]}\n"
                        "  platform.top_speed_mps: {grid: [0.3]}\n");
  const auto reps = expand_sweep(s);
  EXPECT_DOUBLE_EQ(reps[3].scenario.sensors.noise_sd_m, 0.02);
  EXPECT_DOUBLE_EQ(reps[3].scenario.platform.top_speed_mps, 0.3);
}

TEST(SweepExpansion, NoAlgorithmsMeansTheBaseScenariosOwn) {
  const Sweep s = parse("name: t\nbase: ../scenarios/paper-s2.yaml\n");
  ASSERT_EQ(s.study.algorithms.size(), 1u);
  EXPECT_EQ(s.study.algorithms[0],
            core::load_scenario_file((sweeps_dir() / "../scenarios/paper-s2.yaml").string())
                .robot.algorithm);
  EXPECT_EQ(s.num_runs(), 1u);
}

TEST(SweepExpansion, ExpandedFileReadsBackAsTheSameSweep) {
  const Sweep s = parse(std::string(kHeader) +
                        "vary:\n"
                        "  humans[0].path[0].speed_mps: {grid: [0.1, 0.3]}\n"
                        "  sensors.dropout_prob: {uniform: [0.0, 0.1]}\n"
                        "  humans[0].start: {around: [1.5, 0.5], radius_m: 0.2}\n");
  const std::string text = sweep_expanded_yaml(s);
  const Sweep back = parse_sweep(YAML::Load(text), "sweep.expanded.yaml", "/nonexistent");
  EXPECT_EQ(sweep_expanded_yaml(back), text);
  const auto a = expand_sweep(s);
  const auto b = expand_sweep(back);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].values, b[i].values);
    EXPECT_EQ(a[i].seed, b[i].seed);
  }
}

TEST(SweepExpansion, ShardsSplitReplicatesDisjointlyAndCompletely) {
  EXPECT_FALSE(parse_shard("0/3"));
  EXPECT_FALSE(parse_shard("4/3"));
  EXPECT_FALSE(parse_shard("1/0"));
  EXPECT_FALSE(parse_shard("a/3"));
  EXPECT_FALSE(parse_shard("2"));
  ASSERT_TRUE(parse_shard("3/3"));
  // 10 replicates in 4 shards: [0,2) [2,5) [5,7) [7,10)
  size_t next = 0;
  for (size_t k = 1; k <= 4; ++k) {
    const Shard sh{k, 4};
    EXPECT_EQ(sh.first_replicate(10), next);
    next = sh.end_replicate(10);
  }
  EXPECT_EQ(next, 10u);
  EXPECT_EQ((Shard{2, 4}.end_replicate(10)), 5u);
}

// --- errors name the sweep file, line and column ---

TEST(SweepErrors, PathTheSchemaLacksIsReportedAtTheKey) {
  const core::ScenarioError e = error_of(std::string(kHeader) +
                                         "vary:\n"
                                         "  sensors.dropout_prob: {grid: [0.1]}\n"
                                         "  sensors.no_such_key: {grid: [1]}\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), 8);
  EXPECT_EQ(e.column(), 3);
  EXPECT_NE(e.message().find("no_such_key"), std::string::npos) << e.what();
}

TEST(SweepErrors, NameThatCannotNameAFolderIsReportedAtTheName) {
  // the name becomes out/sweep-<name> and figure titles: no slashes, quotes or spaces
  const core::ScenarioError e = error_of("name: \"a/b'c\"\n" + std::string(kHeader).substr(8));
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.column(), 7);
  EXPECT_NE(e.message().find("name must be"), std::string::npos) << e.what();
}

TEST(SweepErrors, IndexPastTheEndOfAListIsReportedAtTheKey) {
  const core::ScenarioError e =
      error_of(std::string(kHeader) + "vary:\n  humans[1].radius_m: {grid: [0.3]}\n");
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.column(), 3);
  EXPECT_NE(e.message().find("past the end"), std::string::npos) << e.what();
}

TEST(SweepErrors, ValueTheScenarioRejectsIsReportedAtTheValue) {
  // a negative walking speed, the third grid value
  const core::ScenarioError e = error_of(std::string(kHeader) +
                                         "vary:\n"
                                         "  humans[0].path[0].speed_mps: {grid: [0.1, 0.3, -1]}\n");
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.column(), 50);
  EXPECT_NE(e.message().find("speed_mps"), std::string::npos) << e.what();
}

TEST(SweepErrors, MalformedEntriesAreReportedWhereTheyAre) {
  EXPECT_EQ(
      error_of(std::string(kHeader) + "vary:\n  sensors.dropout_prob: {uniform: [0.2, 0.1]}\n")
          .line(),
      7);
  EXPECT_EQ(
      error_of(std::string(kHeader) + "vary:\n  sensors.dropout_prob: {range: [0, 1]}\n").column(),
      26);
  EXPECT_EQ(error_of(std::string(kHeader) + "vary:\n  humans[0].start: {around: [1, 0]}\n").line(),
            7);
  EXPECT_EQ(error_of(std::string(kHeader) + "vary:\n  humans[0.start: {grid: [1]}\n").line(), 7);
  EXPECT_EQ(error_of(std::string(kHeader) + "vary:\n  seed: {grid: [1, 2]}\n").line(), 7);
  const core::ScenarioError unknown = error_of(std::string(kHeader) + "repeats: 3\n");
  EXPECT_EQ(unknown.line(), 6);
  EXPECT_EQ(unknown.column(), 1);
  const core::ScenarioError alg =
      error_of("name: t\nbase: ../scenarios/paper-s1.yaml\nalgorithms: [arm-first, wall-hugger]\n");
  EXPECT_EQ(alg.line(), 3);
  EXPECT_EQ(alg.column(), 25);
  EXPECT_EQ(error_of("name: t\nbase: missing.yaml\n").line(), 2);
  EXPECT_EQ(error_of("name: t\nbase: ../scenarios/paper-s1.yaml\nruns_per_point: 0\n").line(), 3);
}

TEST(SweepErrors, ErrorsInTheBaseScenarioNameTheBaseFile) {
  const core::ScenarioError e = error_of(
      "name: t\n"
      "scenario:\n"
      "  name: inline\n"
      "  duration_s: 5\n"
      "  robot: {start: [0, 0], algorithm: arm-first}\n"
      "  humans: [{start: [1, 0], radius_m: -0.2}]\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), 6);
}

TEST(SweepErrors, GridWhosePointCountOverflowsIsRefusedAtVary) {
  // 64 axes of 2 values: 2^64 points, which wrapped to 0 runs in 64-bit arithmetic
  std::string text = "name: t\nbase: ../scenarios/paper-s1.yaml\nvary:\n";
  for (int i = 0; i < 64; ++i)
    text += "  humans[0].path[" + std::to_string(i) + "]: {grid: [0, 1]}\n";
  const core::ScenarioError e = error_of(text);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 1);
  EXPECT_EQ(e.message(),
            "the sweep expands to more than 18446744073709551615 runs (more than "
            "18446744073709551615 grid points x 1 runs_per_point x 1 algorithms); at most "
            "1000000 are allowed: split it into several sweeps");
}

TEST(SweepExpansion, ADeclaredParameterVariesByItsName) {
  // robot.params.NAME over a base that spells the paper parameters the old way
  const Sweep s = parse(std::string(kHeader) +
                        "vary:\n"
                        "  robot.params.safe_distance_mm: {grid: [300, 800]}\n"
                        "  robot.params.arm_mapping: {grid: [geometric, paper]}\n");
  const auto reps = expand_sweep(s);
  ASSERT_EQ(reps.size(), 12u);  // 2 x 2 points x 3 repetitions
  EXPECT_EQ(reps[0].scenario.param("safe_distance_mm"), 300);
  EXPECT_EQ(reps[0].scenario.param("arm_mapping"), 0);
  EXPECT_EQ(reps[11].scenario.param("safe_distance_mm"), 800);
  EXPECT_EQ(reps[11].scenario.param("arm_mapping"), 1);
  // the scoring distance stays the scenario's, the same at every point
  EXPECT_EQ(reps[11].scenario.metrics.safe_distance_m, 0.5);
}

TEST(SweepErrors, AnUndeclaredParameterIsRefusedWithTheValidNames) {
  const core::ScenarioError e =
      error_of(std::string(kHeader) + "vary:\n  robot.params.stop_distance_mm: {grid: [1]}\n");
  EXPECT_THAT(e.message(), HasSubstr("unknown key 'stop_distance_mm' in robot.params of"));
  EXPECT_THAT(e.message(), HasSubstr("safe_distance_mm"));
}

TEST(SweepErrors, TenMillionRunsAreRefusedAtRunsPerPointBeforeAnyExpansion) {
  // 10 points x 500000 repetitions x 2 algorithms = 10^7 runs: refused by parse_sweep, so
  // no scenario is built (the old limit let it start a run of hours)
  const core::ScenarioError e = error_of(
      "name: t\nbase: ../scenarios/paper-s1.yaml\nalgorithms: [arm-first, base-first]\n"
      "runs_per_point: 500000\n"
      "vary:\n  robot.safe_distance_m: {grid: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1]}\n");
  EXPECT_EQ(e.line(), 4);
  EXPECT_EQ(e.column(), 1);
  EXPECT_EQ(e.message(),
            "the sweep expands to 10000000 runs (10 grid points x 500000 runs_per_point x 2 "
            "algorithms); at most 1000000 are allowed: split it into several sweeps");
}

TEST(SweepExpansion, AMillionRunsAreStillAllowed) {
  const Sweep s = parse("name: t\nbase: ../scenarios/paper-s1.yaml\nruns_per_point: 1000000\n");
  EXPECT_EQ(s.num_runs(), 1'000'000u);
}

TEST(SweepExpansion, ShardArithmeticDoesNotWrapAndHugeShardsAreRefused) {
  // (K - 1) * R overflowed 64 bits: shard 2^20 of 2^20 over 2^50 replicates began at 0
  const size_t r = size_t{1} << 50;
  const Shard last{size_t{1} << 20, size_t{1} << 20};
  EXPECT_EQ(last.first_replicate(r), r - (size_t{1} << 30));
  EXPECT_EQ(last.end_replicate(r), r);
  EXPECT_EQ((Shard{kMaxShards, kMaxShards}.end_replicate(SIZE_MAX)), SIZE_MAX);
  EXPECT_TRUE(parse_shard("1000000/1000000"));
  EXPECT_FALSE(parse_shard("1000001/1000001"));
  EXPECT_FALSE(parse_shard("18446744073709551615/18446744073709551615"));
  EXPECT_FALSE(parse_shard("1/18446744073709551616"));
}

}  // namespace
}  // namespace hribench::sweep
