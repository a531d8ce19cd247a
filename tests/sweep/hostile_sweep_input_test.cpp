// Hostile input to the sweep's readers: numbers that are not finite or implausibly large
// anywhere in a sweep file, and results.csv files that no sweep wrote (the fuzz target
// fuzz_results reads the same sweep, tests/fuzz/results_sweep.yaml).
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "hribench/core/input_error.h"
#include "hribench/core/strict_yaml.h"
#include "hribench/sweep/expansion.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/spec.h"
#include "test_support.h"

namespace hribench::sweep {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::StartsWith;

/// A sweep with a grid and a drawn value; NUMBER is put in its place by each case.
std::string sweep_with(const std::string& grid_value, const std::string& uniform_hi) {
  return "name: t\n"
         "scenario:\n"
         "  name: s\n"
         "  duration_s: 2\n"
         "  robot: {start: [0, 0], algorithm: arm-first}\n"
         "  humans: [{start: [2, 0], path: [{go: [0, 0], speed_mps: 0.5}]}]\n"
         "vary:\n"
         "  humans[0].path[0].speed_mps: {grid: [0.5, " +
         grid_value +
         "]}\n"
         "  sensors.dropout_prob: {uniform: [0, " +
         uniform_hi + "]}\n";
}

/// what() of the error that loading and expanding `text` throws.
std::string sweep_error(const std::string& text) {
  try {
    const std::optional<YAML::Node> root = core::load_one_document(text, "t.yaml", "sweep");
    expand_sweep(parse_sweep(root.value_or(YAML::Node()), "t.yaml", "."));
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(HostileSweepInput, NanInfinityAndHugeNumbersInAGridOrARangeAreErrorsAtTheirPosition) {
  for (const std::string bad : {".nan", ".inf", "-.inf", "1e308", "1e309"}) {
    EXPECT_THAT(sweep_error(sweep_with(bad, "0.1")), StartsWith("t.yaml:8:45: ")) << bad;
    EXPECT_THAT(sweep_error(sweep_with("1.0", bad)), StartsWith("t.yaml:9:39: ")) << bad;
  }
}

TEST(HostileSweepInput, BinaryDataAndDeepNestingInASweepFileSaySo) {
  EXPECT_EQ(sweep_error("name: t\n\x01\x02"),
            "t.yaml:2:1: not a text file: byte 0x01 (a sweep file is text)");
  EXPECT_THAT(sweep_error("name: " + std::string(800, '[') + std::string(800, ']')),
              HasSubstr("lists and maps nest too deeply"));
  EXPECT_EQ(sweep_error(""), "t.yaml: the sweep is empty");
}

/// The sweep of the fuzz target: 2 grid points x 2 runs x 2 algorithms.
Sweep fuzz_sweep() {
  return load_sweep_file((test_support::source_dir() / "tests/fuzz/results_sweep.yaml").string());
}

/// what() of the error of reading `text` as its results.csv.
std::string results_error(const std::string& text, bool allow_torn_tail = false) {
  try {
    parse_results_text(text, "results.csv", fuzz_sweep(), allow_torn_tail);
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(HostileSweepInput, AResultsFileNoSweepWroteIsRefusedNamingTheLine) {
  const std::string header = results_csv_text(fuzz_sweep(), {});
  EXPECT_EQ(results_error(""), "results.csv: the file is empty");
  EXPECT_THAT(results_error("\xEF\xBB\xBF" + header),
              StartsWith("results.csv:1: the header is not that of this sweep"));
  std::string crlf = header;
  crlf.insert(crlf.size() - 1, "\r");
  EXPECT_THAT(results_error(crlf), StartsWith("results.csv:1: the line ends in CRLF"));
  EXPECT_THAT(results_error(header + std::string(1000, '\x01') + "\n"),
              MatchesRegex("results\\.csv:2: expected [0-9]+ fields, found 1.*"));
  EXPECT_THAT(results_error(header + "999999999999999999999999,0,arm-first,1\n"),
              MatchesRegex("results\\.csv:2: expected [0-9]+ fields.*"));
  // a torn last row is only dropped when resuming
  EXPECT_EQ(results_error(header + "0,0,arm"), "results.csv:2: the last row is incomplete");
  const ResultsFile torn =
      parse_results_text(header + "0,0,arm", "results.csv", fuzz_sweep(), true);
  EXPECT_TRUE(torn.torn_tail);
  EXPECT_EQ(torn.good_bytes, header.size());
}

}  // namespace
}  // namespace hribench::sweep
