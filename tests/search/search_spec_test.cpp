// Search files: the issue's example reads as written; bad input is an error at its line
// and column.
#include "hribench/search/spec.h"

#include <gtest/gtest.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/core/strict_yaml.h"
#include "test_support.h"

namespace hribench::search {
namespace {

using test_support::source_dir;

Search parse_text(const std::string& text) {
  return parse_search(YAML::Load(text), "t.yaml", source_dir() / "searches");
}

/// The message of the error parse_text throws ("" when it does not), as "LINE:COL: MESSAGE".
std::string error_of(const std::string& text) {
  try {
    parse_text(text);
  } catch (const core::YamlError& e) {
    return fmt::format("{}:{}: {}", e.line(), e.column(), e.message());
  }
  return "";
}

const char* kHead =
    "name: t\n"
    "base: ../scenarios/fast-walker.yaml\n";

TEST(SearchSpec, TheIssuesExampleReadsAsWritten) {
  const Search s = load_search_file((source_dir() / "searches/blind-spot.yaml").string());
  EXPECT_EQ(s.study.name, "blind-spot");
  ASSERT_EQ(s.study.algorithms.size(), 2u);
  EXPECT_EQ(s.budget, 400u);
  EXPECT_EQ(s.population, 40u);  // default: a tenth of the budget
  EXPECT_EQ(s.iterations(), 10u);
  EXPECT_FALSE(s.objective.maximize);
  EXPECT_EQ(s.objective.metric, "min_clearance_m");
  ASSERT_EQ(s.vary.size(), 4u);
  EXPECT_EQ(s.dims(), 6u);  // two polar points and two ranges
  EXPECT_EQ(s.vary[0].kind, BoundKind::kPolar);
  EXPECT_DOUBLE_EQ(s.vary[0].distance_lo_m, 1.0);
  EXPECT_DOUBLE_EQ(s.vary[0].distance_hi_m, 3.0);
  EXPECT_TRUE(s.vary[0].periodic(1));   // the bearing spans a full turn
  EXPECT_FALSE(s.vary[0].periodic(0));  // the distance does not wrap
  EXPECT_DOUBLE_EQ(s.vary[2].lo, 0.1);
  EXPECT_DOUBLE_EQ(s.vary[2].hi, 1.6);
  EXPECT_EQ(s.study.scenario.name, "fast-walker");
}

TEST(SearchSpec, EveryShippedSearchReads) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(source_dir() / "searches")) {
    if (f.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_search_file(f.path().string())) << f.path();
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(SearchSpec, MaximizeAnyNumericMetric) {
  const Search s = parse_text(std::string(kHead) +
                              "objective: {maximize: contact_time_s}\n"
                              "vary:\n  humans[0].radius_m: {range: [0.1, 0.2]}\n");
  EXPECT_TRUE(s.objective.maximize);
  EXPECT_EQ(s.objective.metric, "contact_time_s");
  EXPECT_EQ(s.budget, 200u);  // the default
}

TEST(SearchSpec, BadInputIsAnErrorAtItsLineAndColumn) {
  const std::string h(kHead);
  EXPECT_EQ(error_of(h + "budgt: 3\nvary:\n  humans[0].radius_m: {range: [0.1, 0.2]}\n"),
            "3:1: unknown key 'budgt' in the search (expected: name, base, scenario, algorithms, "
            "seed, budget, population, elite_fraction, smoothing, min_sd, random_baseline, "
            "objective, room, max_person_speed_mps, vary, expanded); did you mean 'budget'?");
  EXPECT_EQ(error_of(h + "objective: {minimize: min_clearence_m}\n"
                         "vary:\n  humans[0].radius_m: {range: [0.1, 0.2]}\n")
                .substr(0, 70),
            "3:23: 'min_clearence_m' is not a numeric metric of summary.json (expec");
  // a person faster than 2.5 m/s is never proposed
  EXPECT_EQ(
      error_of(h + "vary:\n  humans[0].path[0].speed_mps: {range: [0.5, 3.0]}\n").substr(0, 100),
      "4:40: vary 'humans[0].path[0].speed_mps': a person faster than max_person_speed_mps "
      "= 2.5 m/s is nev");
  EXPECT_EQ(error_of(h + "vary:\n  humans[0].start: {polar: {center: [0, 0], distance_m: [1, "
                         "2]}}\n"),
            "4:28: missing required key 'bearing_deg' in a polar bound");
  EXPECT_EQ(error_of(h + "vary:\n  humans[0].radius_m: {range: [0.2, 0.1]}\n"),
            "4:31: range needs lo <= hi, got [0.2, 0.1]");
  // a value the scenario refuses, at the bound's end
  EXPECT_EQ(error_of(h + "vary:\n  humans[0].radius_m: {range: [0.01, 0.2]}\n").substr(0, 48),
            "4:23: vary 'humans[0].radius_m': radius_m must b");
  // a path the schema lacks is blamed on the key
  EXPECT_EQ(error_of(h + "vary:\n  humans[3].radius_m: {range: [0.1, 0.2]}\n").substr(0, 40),
            "4:3: vary 'humans[3].radius_m': index [3");
  EXPECT_EQ(error_of(h + "vary:\n  seed: {range: [1, 2]}\n").substr(0, 35),
            "4:3: vary 'seed': cannot be varied:");
  // a bare list: the message says what to write instead
  EXPECT_EQ(error_of(h + "vary:\n  humans[0].radius_m: [0.1, 0.2]\n"),
            "4:23: vary 'humans[0].radius_m' must be a map, got a list of 2; for an interval to "
            "search, write {range: [lo, hi]}");
  EXPECT_EQ(error_of(h + "vary: {}\n"),
            "3:7: vary must be a non-empty map of scenario paths, got a map");
  EXPECT_EQ(error_of(h + "population: 500\nvary:\n  humans[0].radius_m: {range: [0.1, 0.2]}\n"),
            "3:13: population (500) must be at most the budget (200)");
}

TEST(SearchSpec, BoundsThatAdmitNoPlausibleCaseAreRefused) {
  // every start within 0.3 m of the robot's centre overlaps its 0.25 m rim
  const std::string e = error_of(std::string(kHead) +
                                 "vary:\n  humans[0].start: {polar: {center: [0, 0], distance_m: "
                                 "[0.0, 0.3], bearing_deg: [0, 360]}}\n");
  EXPECT_NE(e.find("4:3: none of 1000 cases drawn within the bounds is plausible"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("overlapping the robot"), std::string::npos) << e;
}

TEST(SearchSpec, ExpandedTextReadsBackAsTheSameSearch) {
  const Search s = load_search_file((source_dir() / "searches/blind-spot.yaml").string());
  const std::string text = search_expanded_yaml(s);
  const Search again = parse_search(YAML::Load(text), "x.yaml", source_dir());
  EXPECT_EQ(search_expanded_yaml(again), text);
  EXPECT_EQ(core::scenario_to_yaml_text(again.study.scenario),
            core::scenario_to_yaml_text(s.study.scenario));
}

}  // namespace
}  // namespace hribench::search
