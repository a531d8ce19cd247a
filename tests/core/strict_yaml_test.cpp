// Tests of the strict YAML layer that the scenario and sweep loaders share: the error's
// position format, each reader with a value it takes and one it refuses, and the map check.
#include "hribench/core/strict_yaml.h"

#include <string>
#include <string_view>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hribench/core/csv.h"
#include "hribench/core/input_error.h"

namespace hribench::core {
namespace {

using ::testing::HasSubstr;

/// The first document of `text`.
YAML::Node doc(const std::string& text) {
  return YAML::Load(text);
}

/// The value under `key` of a one-map document, named by its key.
YamlValue value_of(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.Scalar() == key) return {it->second, it->first, key};
  }
  ADD_FAILURE() << "no key " << key;
  return {};
}

/// The message of the YamlError that `read` throws ("" and a failure when none).
template <class F>
std::string error_of(F read) {
  try {
    read();
  } catch (const YamlError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(InputError, LeavesOutTheUnknownPartsOfThePosition) {
  EXPECT_STREQ(InputError("f.yaml", 3, 4, "bad").what(), "f.yaml:3:4: bad");
  EXPECT_STREQ(InputError("f.csv", 3, 0, "bad").what(), "f.csv:3: bad");
  EXPECT_STREQ(InputError("f.csv", 0, 0, "bad").what(), "f.csv: bad");
  EXPECT_STREQ(InputError("", 0, 0, "firmware x: bad").what(), "firmware x: bad");
  const InputError e("f.yaml", 3, 4, "bad");
  EXPECT_EQ(e.file(), "f.yaml");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 4);
  EXPECT_EQ(e.message(), "bad");
}

TEST(InputError, IsTheBaseOfTheLoadersErrors) {
  // one catch at the command line's edge takes each of them
  const CsvError csv("t.csv", 2, 5, "column 'x' is empty");
  const YamlError yaml("s.yaml", 1, 7, "name must be");
  const InputError& a = csv;
  const InputError& b = yaml;
  EXPECT_STREQ(a.what(), "t.csv:2:5: column 'x' is empty");
  EXPECT_STREQ(b.what(), "s.yaml:1:7: name must be");
}

TEST(StrictYaml, ErrorsNameTheNodesLineAndColumn) {
  const StrictReader r("x.yaml");
  const YAML::Node root = doc("a: 1\nspeed_mps: -0.5\n");
  try {
    r.number(value_of(root, "speed_mps"), positive_up_to(10.0));
    FAIL() << "no error for a negative speed";
  } catch (const YamlError& e) {
    EXPECT_STREQ(e.what(), "x.yaml:2:12: speed_mps must be > 0, got -0.5");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 12);
  }
}

TEST(StrictYaml, NumbersAreFiniteUnquotedAndInRange) {
  const StrictReader r("x.yaml");
  const YAML::Node root = doc("a: +2e1\nb: \"20\"\nc: .inf\nd: ten\ne: 1.5\nf:\n");
  EXPECT_EQ(r.number(value_of(root, "a")), 20.0);
  EXPECT_THAT(error_of([&] { r.number(value_of(root, "b")); }),
              HasSubstr("b must be a number, got the string \"20\""));
  EXPECT_THAT(error_of([&] { r.number(value_of(root, "c")); }),
              HasSubstr("c must be a finite number, got .inf"));
  EXPECT_THAT(error_of([&] { r.number(value_of(root, "d")); }),
              HasSubstr("d must be a number, got 'ten'"));
  EXPECT_THAT(error_of([&] { r.number(value_of(root, "e"), closed(0.0, 1.0)); }),
              HasSubstr("e must be <= 1, got 1.5"));
  EXPECT_THAT(error_of([&] { r.number(value_of(root, "e"), open(1.5, 2.0)); }),
              HasSubstr("e must be > 1.5, got 1.5"));
  // a null value is reported at its key, line 6 column 1
  EXPECT_EQ(error_of([&] { r.number(value_of(root, "f")); }),
            "x.yaml:6:1: f must be a number, got nothing");
}

TEST(StrictYaml, NumbersHaveOneSignAndNoNanOrInfinitySpelling) {
  const StrictReader r("x.yaml");
  const YAML::Node root =
      doc("a: +-1\nb: -+1\nc: nan\nd: inf\ne: -Infinity\nf: .NaN\ng: ++1\nh: -1\n");
  // "+-1" was read as -1
  EXPECT_EQ(error_of([&] { r.number(value_of(root, "a")); }),
            "x.yaml:1:4: a must be a number, got '+-1'");
  EXPECT_THAT(error_of([&] { r.number(value_of(root, "b")); }),
              HasSubstr("b must be a number, got '-+1'"));
  for (const char* key : {"c", "d", "e", "f"}) {
    EXPECT_THAT(error_of([&] { r.number(value_of(root, key)); }),
                HasSubstr(std::string(key) + " must be a finite number, got "));
  }
  EXPECT_THAT(error_of([&] { r.number(value_of(root, "g")); }),
              HasSubstr("g must be a number, got '++1'"));
  EXPECT_EQ(r.number(value_of(root, "h")), -1.0);
}

TEST(StrictYaml, HugeValuesAreEchoedShortened) {
  const StrictReader r("x.yaml");
  const std::string big = "1" + std::string(309, '0');  // 1e309, out of a double's range
  const YAML::Node root = doc("a: " + big + "\nb: 1e308\nc: " + std::string(40, 'x') + "\n");
  EXPECT_EQ(error_of([&] { r.number(value_of(root, "a")); }),
            "x.yaml:1:4: a is out of the range of a double: 10000000000000000000... (310 "
            "characters)");
  EXPECT_EQ(error_of([&] { r.number(value_of(root, "b"), closed(0.0, 1e6)); }),
            "x.yaml:2:4: b must be <= 1000000, got 1e308");
  EXPECT_EQ(error_of([&] { r.count(value_of(root, "a")); }),
            "x.yaml:1:4: a must be <= 18446744073709551615, got 10000000000000000000... (310 "
            "characters)");
  EXPECT_EQ(error_of([&] { r.number(value_of(root, "c")); }),
            "x.yaml:3:4: c must be a number, got 'xxxxxxxxxxxxxxxxxxxx... (40 characters)'");
}

TEST(StrictYaml, CountsAreNonNegativeIntegersWithinTheirBounds) {
  const StrictReader r("x.yaml");
  const YAML::Node root = doc("a: 7\nb: 1.5\nc: -1\nd: 0\ne: 18446744073709551616\n");
  EXPECT_EQ(r.count(value_of(root, "a")), 7u);
  EXPECT_THAT(error_of([&] { r.count(value_of(root, "b")); }),
              HasSubstr("b must be a non-negative integer, got '1.5'"));
  EXPECT_THAT(error_of([&] { r.count(value_of(root, "c")); }),
              HasSubstr("c must be a non-negative integer, got '-1'"));
  EXPECT_THAT(error_of([&] { r.count(value_of(root, "d"), 1, 10); }),
              HasSubstr("d must be >= 1, got 0"));
  EXPECT_THAT(error_of([&] { r.count(value_of(root, "a"), 1, 5); }),
              HasSubstr("a must be <= 5, got 7"));
  // one past the largest 64-bit count
  EXPECT_THAT(error_of([&] { r.count(value_of(root, "e")); }),
              HasSubstr("e must be <= 18446744073709551615"));
}

TEST(StrictYaml, PointsAreTwoNumbers) {
  const StrictReader r("x.yaml");
  const YAML::Node root = doc("a: [1, -2.5]\nb: [1, 2, 3]\nc: [1, north]\n");
  EXPECT_EQ(r.point(value_of(root, "a")), sim::Vec2(1.0, -2.5));
  EXPECT_THAT(error_of([&] { r.point(value_of(root, "b")); }),
              HasSubstr("b must be a list of 2 numbers [x, y], got a list of 3"));
  EXPECT_EQ(error_of([&] { r.point(value_of(root, "c")); }),
            "x.yaml:3:8: c[1] must be a number, got 'north'");
}

TEST(StrictYaml, NamesFromAListSuggestTheClosest) {
  const StrictReader r("x.yaml");
  constexpr std::string_view kNames[] = {"geometric", "paper"};
  const YAML::Node root = doc("a: paper\nb: papr\nc: arm-frist\nd: base-first\n");
  EXPECT_EQ(r.choose(value_of(root, "a"), kNames, "mapping"), 1u);
  EXPECT_THAT(error_of([&] { r.choose(value_of(root, "b"), kNames, "mapping"); }),
              HasSubstr("unknown mapping 'papr' (expected: geometric, paper); did you mean "
                        "'paper'?"));
  EXPECT_THAT(error_of([&] { r.algorithm(value_of(root, "c")); }),
              HasSubstr("unknown algorithm 'arm-frist' (expected: arm-first, base-first, "
                        "nearest-first, ssm, potential-field); did "
                        "you mean 'arm-first'?"));
  EXPECT_EQ(r.algorithm(value_of(root, "d")), controller::AlgorithmId::kBaseFirst);
}

TEST(StrictYaml, MapsHoldOnlyKnownKeysOnce) {
  const StrictReader r("x.yaml");
  constexpr std::string_view kKeys[] = {"go", "speed_mps", "wait_s"};
  const YAML::Node ok = doc("leg: {go: [1, 0], speed_mps: 0.5}\n");
  const YamlEntries e = r.entries(value_of(ok, "leg"), "a path leg", kKeys);
  ASSERT_EQ(e.items.size(), 2u);
  EXPECT_NE(e.find("speed_mps"), nullptr);
  EXPECT_EQ(e.find("wait_s"), nullptr);
  EXPECT_EQ(error_of([&] {
              r.entries(value_of(doc("leg:\n  go: 1\n  sped_mps: 2\n"), "leg"), "a path leg",
                        kKeys);
            }),
            "x.yaml:3:3: unknown key 'sped_mps' in a path leg (expected: go, speed_mps, "
            "wait_s); did you mean 'speed_mps'?");
  EXPECT_EQ(error_of([&] {
              r.entries(value_of(doc("leg:\n  go: 1\n  go: 2\n"), "leg"), "a path leg", kKeys);
            }),
            "x.yaml:3:3: duplicate key 'go' in a path leg (first at line 2)");
  EXPECT_THAT(error_of([&] { r.entries(value_of(doc("leg: [1]\n"), "leg"), "a leg", kKeys); }),
              HasSubstr("leg must be a map, got a list of 1"));
  EXPECT_EQ(error_of([&] { r.fail_missing(e, "wait_s", "a path leg"); }),
            "x.yaml:1:6: missing required key 'wait_s' in a path leg");
  // a null section reads as empty
  EXPECT_TRUE(r.entries(value_of(doc("leg:\n"), "leg"), "a path leg", kKeys).items.empty());
}

TEST(StrictYaml, DescribesWhatANodeHolds) {
  const YAML::Node root = doc("a: [1, 2]\nb: {c: 1}\nd: x\ne: \"20\"\nf:\n");
  EXPECT_EQ(describe(root["a"]), "a list of 2");
  EXPECT_EQ(describe(root["b"]), "a map");
  EXPECT_EQ(describe(root["d"]), "'x'");
  EXPECT_EQ(describe(root["e"]), "the string \"20\"");
  EXPECT_EQ(describe(root["f"]), "nothing");
  EXPECT_TRUE(is_quoted(root["e"]));
  EXPECT_FALSE(is_quoted(root["d"]));
}

TEST(StrictYaml, NamesMustBeFolderSafe) {
  EXPECT_TRUE(is_valid_name("paper-s1_v2.0"));
  EXPECT_FALSE(is_valid_name(""));
  EXPECT_FALSE(is_valid_name(".."));
  EXPECT_FALSE(is_valid_name("a/b"));
  EXPECT_FALSE(is_valid_name(std::string(129, 'a')));
  const StrictReader r("x.yaml");
  const YAML::Node root = doc("name: head on\n");
  EXPECT_EQ(error_of([&] { r.check_name(root["name"], "head on"); }),
            "x.yaml:1:7: name must be 1 to 128 of the characters A-Z a-z 0-9 . _ - (it names "
            "output directories), got 'head on'");
}

TEST(StrictYaml, FilesThatCannotBeReadAndSyntaxErrors) {
  const std::string missing = ::testing::TempDir() + "/no-such-input.yaml";
  EXPECT_THAT(error_of([&] { read_yaml_file(missing, "sweep"); }),
              HasSubstr(missing + ": cannot open the sweep: "));
  EXPECT_EQ(error_of([&] { read_yaml_file(::testing::TempDir(), "scenario"); }),
            ::testing::TempDir() + ": cannot read the scenario: it is a directory");
  try {
    YAML::Load("a: [1, 2\n");
    FAIL() << "yaml-cpp took an unclosed list";
  } catch (const YAML::Exception& e) {
    const YamlError err = syntax_error(e, "x.yaml");
    EXPECT_THAT(err.what(), HasSubstr("x.yaml:2:1: YAML syntax error: "));
  }
}

}  // namespace
}  // namespace hribench::core
