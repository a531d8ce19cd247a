// Bad input of every kind leaves the command line alike: one line on stderr,
// "hribench: FILE:LINE:COLUMN: MESSAGE", exit status 2, nothing on stdout and nothing
// written. main() catches core::InputError once for every command.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.h"

namespace hribench {
namespace {

namespace fs = std::filesystem;

class InputErrorsCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test_support::fresh_dir("input-errors"); }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `hribench ARGS` in the scratch folder.
  test_support::CommandResult run(const std::string& args) {
    return test_support::run_in(dir_, "'" HRIBENCH_EXE "' " + args);
  }
  /// Expects the bad-input ending with exactly `message` on stderr and no "x" folder.
  void expect_bad_input(const std::string& args, const std::string& message) {
    const test_support::CommandResult r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err, "hribench: " + message + "\n") << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_FALSE(fs::exists(dir_ / "x")) << args;
  }
  /// Expects a command-line error (exit status 2, nothing written) whose stderr holds `part`.
  void expect_bad_option(const std::string& args, const std::string& part) {
    const test_support::CommandResult r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_NE(r.err.find(part), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_FALSE(fs::exists(dir_ / "x")) << args;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << args;
  }
  /// A valid five-second scenario, s.yaml.
  void write_scenario() {
    test_support::write(dir_ / "s.yaml",
                        "name: s\nduration_s: 5\nrobot: {start: [0, 0], algorithm: arm-first}\n"
                        "humans: [{start: [1, 0]}]\n");
  }
  fs::path dir_;
};

TEST_F(InputErrorsCli, ACsvErrorNamesFileLineColumn) {
  test_support::write(dir_ / "bad.csv", "dt_ms,dd_cm\n2000,38\n2500,5o.5\n");
  expect_bad_input("calibrate bad.csv --out x",
                   "bad.csv:3:6: column 'dd_cm': '5o.5' is not a number");
}

TEST_F(InputErrorsCli, CalibrateRefusesAFitThatRunWouldRefuse) {
  // 5000 cm/ms is 50,000 m/s: run's top_speed_mps stops at 10 m/s, so calibrate does too
  test_support::write(dir_ / "fast.csv", "dt_ms,dd_cm\n1,5000\n2,10000\n");
  expect_bad_input("calibrate fast.csv --out x",
                   "fast.csv: the fit is no robot's: top_speed_mps must be <= 10, got 50000 "
                   "(valid: [0.001, 10] m/s: from a 1 mm/s crawl to 10 m/s, faster than any base "
                   "that shares space with people (the paper's is 0.2 m/s)); check the units "
                   "(dt_ms in milliseconds, dd_cm in centimetres)");
  // 0.2 m/s after a 100 s lag: no motor lags a minute
  test_support::write(dir_ / "late.csv", "dt_ms,dd_cm\n200000,2000\n300000,4000\n");
  const test_support::CommandResult late = run("calibrate late.csv --out x");
  EXPECT_EQ(late.status, 2);
  EXPECT_THAT(late.err,
              ::testing::HasSubstr(
                  "spin_up_tau_s (the fitted lag |t0|) must be <= 60, got 100 (valid: [0, 60] s"));
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  // numbers whose ratios would overflow to infinity (nulls in calibration.json) are refused
  // by the CSV reader already, at their cell
  test_support::write(dir_ / "inf.csv", "dt_ms,dd_cm\n1e-300,1e300\n2e-300,1e300\n");
  const test_support::CommandResult inf = run("calibrate inf.csv --out x");
  EXPECT_EQ(inf.status, 2);
  EXPECT_THAT(inf.err, ::testing::HasSubstr("inf.csv:2:8: column 'dd_cm': 1e300 is out of range"));
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

TEST_F(InputErrorsCli, AScenarioErrorNamesFileLineColumn) {
  test_support::write(dir_ / "bad.yaml",
                      "name: s\nduration_s: 5\nrobot: {start: [0, 0], algorithm: arm-first}\n"
                      "humans: [{start: [1, 0], radius_m: -1}]\n");
  expect_bad_input("run bad.yaml --out x",
                   "bad.yaml:4:36: radius_m must be >= 0.05, got -1 (valid: [0.05, 2] m: from a "
                   "child's leg (5 cm) to a person with a trolley (2 m))");
}

TEST_F(InputErrorsCli, ASweepErrorNamesFileLineColumn) {
  test_support::write(dir_ / "bad.yaml", "name: t\nbase: missing.yaml\n");
  expect_bad_input("sweep bad.yaml --out x",
                   "bad.yaml:2:7: base scenario 'missing.yaml' not found (looked for "
                   "missing.yaml)");
  test_support::write(dir_ / "s.yaml",
                      "name: s\nduration_s: 5\nrobot: {start: [0, 0], algorithm: arm-first}\n"
                      "humans: [{start: [1, 0]}]\n");
  test_support::write(dir_ / "seed.yaml", "name: t\nbase: s.yaml\nseed: -1\n");
  expect_bad_input("sweep seed.yaml --out x",
                   "seed.yaml:3:7: seed must be a non-negative integer, got '-1'");
}

TEST_F(InputErrorsCli, AResultsErrorNamesTheFile) {
  fs::create_directories(dir_ / "shard");
  const test_support::CommandResult r = run("merge shard --out x");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("hribench: shard/", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

TEST_F(InputErrorsCli, SeedsAreDecimalIntegersOfSixtyFourBits) {
  write_scenario();
  // each of these once became a seed: 2^64 - 1, 2^64 - 1, 2^64 - 1, 16, the default
  std::vector<std::string> commands = {"run s.yaml --out x"};
  // fil shares the option (built only with simavr); the seed is checked before the ELF
  if (run("fil --help").status == 0) commands.push_back("fil none.elf s.yaml --out x");
  for (const char* seed : {"-1", "18446744073709551616", "99999999999999999999999", "0x10", "''",
                           "' 5'", "+5", "1e3"}) {
    for (const std::string& command : commands) {
      expect_bad_option(command + " --seed " + seed,
                        "--seed: expected a decimal integer from 0 to 18446744073709551615");
    }
  }
  const test_support::CommandResult max = run("run s.yaml --out x --seed 18446744073709551615");
  EXPECT_EQ(max.status, 0) << max.err;
  EXPECT_NE(max.out.find("seed 18446744073709551615"), std::string::npos) << max.out;
}

TEST_F(InputErrorsCli, EmptyOutAndAlgorithmAreErrorsNotTheDefault) {
  write_scenario();
  expect_bad_option("run s.yaml --out ''", "--out: must not be empty");
  expect_bad_option("run s.yaml --out x --algorithm ''", "--algorithm: must not be empty");
  expect_bad_option("sweep s.yaml --out ''", "--out: must not be empty");
}

TEST_F(InputErrorsCli, SweepJobsAndShardsAreBounded) {
  write_scenario();
  test_support::write(dir_ / "t.yaml", "name: t\nbase: s.yaml\n");
  // 100000 threads ended in std::terminate
  expect_bad_option("sweep t.yaml --out x --jobs 100000", "--jobs");
  expect_bad_option("sweep t.yaml --out x --jobs 0", "--jobs");
  expect_bad_input("sweep t.yaml --out x --shard 18446744073709551615/18446744073709551615",
                   "--shard: expected K/N with 1 <= K <= N <= 1000000, got "
                   "'18446744073709551615/18446744073709551615'");
}

TEST_F(InputErrorsCli, ASweepFileHoldsOneDocument) {
  write_scenario();
  test_support::write(dir_ / "two.yaml", "name: t\nbase: s.yaml\n---\nname: u\n");
  expect_bad_input("sweep two.yaml --out x",
                   "two.yaml:4:1: a sweep file holds one YAML document, found a second one");
}

TEST_F(InputErrorsCli, AnAlgorithmInsideAVariedMapIsRefused) {
  write_scenario();
  test_support::write(dir_ / "alg.yaml",
                      "name: t\nbase: s.yaml\nvary:\n"
                      "  robot: {grid: [{start: [0, 0], algorithm: base-first}]}\n");
  expect_bad_input("sweep alg.yaml --out x",
                   "alg.yaml:4:34: vary 'robot': 'robot.algorithm' cannot be varied: list the "
                   "algorithms under `algorithms:` instead");
}

TEST_F(InputErrorsCli, AnOverlargeSweepIsRefusedBeforeAnythingIsWritten) {
  write_scenario();
  test_support::write(dir_ / "big.yaml",
                      "name: t\nbase: s.yaml\nruns_per_point: 1000000\n"
                      "vary:\n  robot.safe_distance_m: {grid: [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, "
                      "0.9, 1.0, 1.1, 1.2]}\n");
  expect_bad_input("sweep big.yaml --out x",
                   "big.yaml:3:1: the sweep expands to 10000000 runs (10 grid points x 1000000 "
                   "runs_per_point x 1 algorithms); at most 1000000 are allowed: split it into "
                   "several sweeps");
}

// A mistyped command is named, with the list of commands, not "A subcommand is required".
TEST_F(InputErrorsCli, AnUnknownCommandIsNamed) {
  write_scenario();
  expect_bad_option("rn s.yaml --out x", "hribench: unknown command 'rn' (expected: ");
  const test_support::CommandResult r = run("rn s.yaml");
  EXPECT_NE(r.err.find(", run, "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("subcommand is required"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hribench
