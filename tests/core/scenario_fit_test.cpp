// A scenario fits a run when it has the run's name and as many people as its trace; a run
// that names no scenario, or compare --force-different, skips the name but never the people.
#include <string>

#include <gtest/gtest.h>

#include "hribench/core/scenario_fit.h"

namespace hribench::core {
namespace {

Scenario two_people_scenario() {
  Scenario s;
  s.name = "paper-s1";
  s.source = "scenarios/paper-s1.yaml";
  s.humans.resize(2);
  return s;
}

std::string error_of(const Scenario& s, const RunScenario& run, bool any_name = false) {
  try {
    check_scenario_fits_run(s, run, any_name);
  } catch (const RunDirError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioFit, TheRightScenarioFits) {
  EXPECT_EQ(error_of(two_people_scenario(), {"out/r", "paper-s1", 2}), "");
}

TEST(ScenarioFit, AnotherScenarioIsNamedWithTheFileThatSaysSo) {
  EXPECT_EQ(error_of(two_people_scenario(), {"out/r", "paper-s2", 2}),
            "scenarios/paper-s1.yaml: scenario 'paper-s1', but out/r/summary.json says the run "
            "is of 'paper-s2'");
  // compare --force-different, or a run that does not name its scenario
  EXPECT_EQ(error_of(two_people_scenario(), {"out/r", "paper-s2", 2}, true), "");
  EXPECT_EQ(error_of(two_people_scenario(), {"out/r", "", 2}), "");
}

TEST(ScenarioFit, ThePeopleMustBeAsManyWhateverTheName) {
  const std::string want = "out/r/trace.csv: 3 person(s), but scenario 'paper-s1' has 2";
  EXPECT_EQ(error_of(two_people_scenario(), {"out/r", "paper-s1", 3}), want);
  EXPECT_EQ(error_of(two_people_scenario(), {"out/r", "paper-s2", 3}, true), want);
  EXPECT_EQ(error_of(two_people_scenario(), {"out/r", "", 3}), want);
}

}  // namespace
}  // namespace hribench::core
