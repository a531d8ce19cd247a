// Hostile input at the reader layer (strict YAML, CSV, text checks): every case gives an
// InputError at a position a person can check, or reads as the file means; none crashes,
// hangs or exhausts memory. The cases are those of issue 11 that belong to the readers.
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "hribench/core/csv.h"
#include "hribench/core/input_error.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/core/strict_yaml.h"
#include "hribench/core/text_input.h"
#include "test_support.h"

namespace hribench::core {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

/// A small valid scenario, one key a line.
const std::string kScenario =
    "name: hostile\n"
    "duration_s: 2\n"
    "robot:\n"
    "  start: [0, 0]\n"
    "  algorithm: arm-first\n"
    "humans:\n"
    "  - start: [2, 0]\n";

/// The error of parsing `text` as a scenario ("" and a failure when it parses).
std::string scenario_error(const std::string& text) {
  try {
    parse_scenario_text(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text.substr(0, 200);
  return "";
}

/// The error of parsing `text` as a CSV table ("" and a failure when it parses).
std::string csv_error(const std::string& text) {
  try {
    parse_csv(text, "t.csv");
  } catch (const CsvError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text.substr(0, 200);
  return "";
}

/// Every number of a scenario as the bench writes it, with its place in the text.
struct NumberAt {
  size_t pos;
  size_t len;
  int line, column;
};

void collect_numbers(const YAML::Node& n, std::vector<NumberAt>* out) {
  if (n.IsScalar()) {
    double x = 0.0;
    if (YAML::convert<double>::decode(n, x) && !is_quoted(n)) {
      out->push_back({static_cast<size_t>(n.Mark().pos), n.Scalar().size(), n.Mark().line + 1,
                      n.Mark().column + 1});
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n) collect_numbers(item, out);
  } else if (n.IsMap()) {
    for (const auto& kv : n) collect_numbers(kv.second, out);
  }
}

TEST(HostileInput, NanInfinityAndHugeNumbersAnywhereInAScenarioAreErrorsAtTheirPosition) {
  // every key of the scenario, defaults included, as scenario.yaml of a run writes it
  const std::string text = scenario_to_yaml_text(
      load_scenario_file((test_support::source_dir() / "scenarios/paper-s1.yaml").string()));
  std::vector<NumberAt> numbers;
  collect_numbers(YAML::Load(text), &numbers);
  ASSERT_GT(numbers.size(), 30u);  // every constant of the robot, the sonars, the platform
  for (const NumberAt& at : numbers) {
    for (const std::string bad : {".nan", ".inf", "-.inf", "1e308", "-1e308", "1e309"}) {
      std::string t = text;
      t.replace(at.pos, at.len, bad);
      const std::string where =
          "s.yaml:" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": ";
      EXPECT_THAT(scenario_error(t), StartsWith(where)) << bad << " at " << where;
    }
  }
}

TEST(HostileInput, A1e308CoordinateIsRefusedAtItsPosition) {
  // every key now has a plausible range (docs/scenarios.md), which refuses it first; the
  // reader's own 1e9 bound stays behind it for any number read without one
  EXPECT_EQ(scenario_error("name: x\nduration_s: 2\nrobot: {start: [1e308, 0], algorithm: "
                           "arm-first}\nhumans: []\n"),
            "s.yaml:3:17: start[0] must be <= 1000, got 1e308 (valid: [-1000, 1000] m: the bench "
            "is at most a 2 km square around the origin, where the geometry keeps "
            "sub-micrometre precision)");
}

TEST(HostileInput, AnEmptyFileSaysSo) {
  EXPECT_EQ(scenario_error(""), "s.yaml: the scenario is empty");
  EXPECT_EQ(scenario_error("# only a comment\n"), "s.yaml: the scenario is empty");
  EXPECT_EQ(csv_error(""), "t.csv: empty file: no header row");
}

TEST(HostileInput, BinaryDataIsNotATextFile) {
  std::string garbage = "name: x\n";
  for (int i = 0; i < 256; ++i) garbage += static_cast<char>(i);
  EXPECT_EQ(scenario_error(garbage),
            "s.yaml:2:1: not a text file: byte 0x00 (a scenario file is text)");
  EXPECT_EQ(csv_error("a,b\n1,\x01\n"),
            "t.csv:2:3: not a text file: byte 0x01 (a CSV table file is text)");
  EXPECT_EQ(scenario_error("name: caf\xC3\n"),
            "s.yaml:1:10: byte 0xC3 is not UTF-8 text (save the scenario file as UTF-8)");
  // an image, as someone might pass a figure for a scenario
  EXPECT_EQ(scenario_error("\x89PNG\r\n\x1a\n"),
            "s.yaml:1:1: byte 0x89 is not UTF-8 text (save the scenario file as UTF-8)");
}

TEST(HostileInput, ByteOrderMarkCrlfAndCrOnlyLineEndsRead) {
  const Scenario plain = parse_scenario_text(kScenario, "s.yaml");
  std::string crlf, cr;
  for (const char c : kScenario) {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    cr += c == '\n' ? '\r' : c;
  }
  for (const std::string& t : {"\xEF\xBB\xBF" + kScenario, crlf, cr, "\xEF\xBB\xBF" + cr}) {
    const Scenario s = parse_scenario_text(t, "s.yaml");
    EXPECT_EQ(s.name, plain.name);
    EXPECT_EQ(s.duration_s, plain.duration_s);
    ASSERT_EQ(s.humans.size(), 1u);
    EXPECT_EQ(s.humans[0].start, plain.humans[0].start);
  }
  // and errors in such files name the line an editor shows
  EXPECT_EQ(scenario_error("name: x\rduration_s: -1\r"),
            "s.yaml:2:13: duration_s must be >= 0.001, got -1 (valid: [0.001, 3600] s: at least "
            "one 1 ms simulation step (a shorter run holds no control loop), at most an hour)");
  for (const std::string& t :
       {std::string("\xEF\xBB\xBF"
                    "dt_ms,dd_cm\n1,2\n"),
        std::string("dt_ms,dd_cm\r\n1,2\r\n"), std::string("dt_ms,dd_cm\r1,2\r")}) {
    const CsvTable table = parse_csv(t, "t.csv");
    ASSERT_EQ(table.header, (std::vector<std::string>{"dt_ms", "dd_cm"}));
    ASSERT_EQ(table.rows.size(), 1u);
    EXPECT_EQ(table.number(0, 1), 2.0);
  }
  EXPECT_EQ(csv_error("a,b\r1,2\r3\r"), "t.csv:3:2: 1 field(s), but the header has 2");
}

TEST(HostileInput, DeepNestingSaysHowDeep) {
  const std::string deep =
      "name: x\nduration_s: " + std::string(1000, '[') + std::string(1000, ']') + "\n";
  EXPECT_THAT(scenario_error(deep), HasSubstr("lists and maps nest too deeply"));
  EXPECT_THAT(scenario_error(deep), StartsWith("s.yaml:2:"));
}

TEST(HostileInput, AStrayCommaIsASyntaxErrorNotAHang) {
  // yaml-cpp's LoadAll looped for ever on these (found by fuzz_scenario)
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(scenario_error(","),
            "s.yaml:1:1: YAML syntax error: a ',' outside [a, list] or {a: map} (quote a text "
            "that holds one)");
  EXPECT_THAT(scenario_error("# a comment\n, about 0.4 s after crossing\n"),
              StartsWith("s.yaml:2:1: YAML syntax error: a ','"));
  EXPECT_THAT(scenario_error("[1, 2],"), StartsWith("s.yaml:1:7: YAML syntax error: a ','"));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  // a second document is still named as one
  EXPECT_EQ(scenario_error(kScenario + "---\nname: y\n"),
            "s.yaml:9:1: a scenario file holds one YAML document, found a second one");
}

TEST(HostileInput, AnAliasBombIsRefusedQuickly) {
  // ten levels of nine aliases each: 9^10 values once expanded, 500 bytes of text
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 10; ++i) {
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 9; ++k) bomb += (k ? ", *a" : "*a") + std::to_string(i - 1);
    bomb += "]\n";
  }
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(scenario_error(bomb),
            "s.yaml: the scenario expands to more than 100000 values (aliases of aliases?); write "
            "it out instead");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  // a few aliases, as a person writes them, are fine
  const Scenario s = parse_scenario_text(
      "name: x\nduration_s: 2\nrobot: {start: &origin [0, 0], algorithm: arm-first}\n"
      "humans: [{start: [2, 0], path: [{go: *origin, speed_mps: 0.5}]}]\n",
      "s.yaml");
  EXPECT_EQ(s.humans[0].path[0].target, s.robot.start);
}

TEST(HostileInput, A100MegabyteFileIsRefusedBeforeItIsRead) {
  const auto dir = test_support::fresh_dir("hostile-big");
  const auto big = dir / "big.yaml";
  test_support::write(big, kScenario);
  std::filesystem::resize_file(big, 100u << 20);  // sparse: no 100 MB written
  const auto start = std::chrono::steady_clock::now();
  try {
    load_scenario_file(big.string());
    ADD_FAILURE() << "a 100 MB scenario was read";
  } catch (const YamlError& e) {
    EXPECT_EQ(std::string(e.what()),
              big.string() + ": the scenario file is 104857600 bytes; at most 1048576 are read");
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  const auto big_csv = dir / "big.csv";
  test_support::write(big_csv, "a\n");
  std::filesystem::resize_file(big_csv, (256u << 20) + 1);
  EXPECT_THROW(read_csv_file(big_csv.string()), CsvError);
  std::filesystem::remove_all(dir);
}

TEST(HostileInput, EndlessInputsStopAtTheLimit) {
  // a device that never ends: read_file stops past the limit instead of filling memory
  try {
    load_scenario_file("/dev/zero");
    ADD_FAILURE() << "/dev/zero was read";
  } catch (const YamlError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/dev/zero: the scenario file is larger than 1048576 bytes, the most read");
  }
}

TEST(HostileInput, CsvNumbersAreFiniteAndPlausibleAndEchoedShort) {
  const CsvTable t =
      parse_csv("dt_ms,dd_cm\nnan,inf\n1e308,-1e308\n" + std::string(309, '9') + ",1\n", "t.csv");
  const auto error_of = [&](size_t row, size_t col) {
    try {
      t.number(row, col);
    } catch (const CsvError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of(0, 0), "t.csv:2:1: column 'dt_ms': 'nan' is not a number");
  EXPECT_EQ(error_of(0, 1), "t.csv:2:5: column 'dd_cm': 'inf' is not a number");
  EXPECT_EQ(error_of(1, 0),
            "t.csv:3:1: column 'dt_ms': 1e308 is out of range (no value the bench reads is larger "
            "than 1e9 in magnitude)");
  EXPECT_THAT(error_of(1, 1), StartsWith("t.csv:3:7: column 'dd_cm': -1e308 is out of range"));
  EXPECT_EQ(
      error_of(2, 0),
      "t.csv:4:1: column 'dt_ms': '99999999999999999999... (309 characters)' is not a number");
}

}  // namespace
}  // namespace hribench::core
