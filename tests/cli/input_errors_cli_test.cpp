// Bad input of every kind leaves the command line alike: one line on stderr,
// "hribench: FILE:LINE:COLUMN: MESSAGE", exit status 2, nothing on stdout and nothing
// written. main() catches core::InputError once for every command.
#include <cstdlib>
#include <filesystem>
#include <string>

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
  fs::path dir_;
};

TEST_F(InputErrorsCli, ACsvErrorNamesFileLineColumn) {
  test_support::write(dir_ / "bad.csv", "dt_ms,dd_cm\n2000,38\n2500,5o.5\n");
  expect_bad_input("calibrate bad.csv --out x",
                   "bad.csv:3:6: column 'dd_cm': '5o.5' is not a number");
}

TEST_F(InputErrorsCli, AScenarioErrorNamesFileLineColumn) {
  test_support::write(dir_ / "bad.yaml",
                      "name: s\nduration_s: 5\nrobot: {start: [0, 0], algorithm: arm-first}\n"
                      "humans: [{start: [1, 0], radius_m: -1}]\n");
  expect_bad_input("run bad.yaml --out x", "bad.yaml:4:36: radius_m must be > 0, got -1");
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

}  // namespace
}  // namespace hribench
