// People in whole runs: the shipped people scenarios do what their comments say (scared
// never within 1 m over 50 seeds, curious stops at its 1.5 m, ...), no body ever presses
// more than 1 cm into another in any shipped scenario, and reactive runs are deterministic.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "test_support.h"

namespace hribench::core {
namespace {

namespace fs = std::filesystem;

Scenario shipped(const std::string& name) {
  return load_scenario_file((test_support::source_dir() / "scenarios" / name).string());
}

std::vector<fs::path> all_shipped() {
  std::vector<fs::path> out;
  for (const char* dir : {"scenarios", "scenarios/people"}) {
    for (const auto& e : fs::directory_iterator(test_support::source_dir() / dir)) {
      if (e.path().extension() == ".yaml") out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(PeopleRuns, AScaredPersonNeverComesWithinOneMetreOverFiftySeeds) {
  Scenario s = shipped("people/scared.yaml");
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    s.seed = seed;
    s.sensors.noise_sd_m = 0.01;  // the seed then changes what the robot hears
    const RunOutput out = run_native(s, false);
    EXPECT_GT(out.summary.min_clearance_m, 1.0) << "seed " << seed;
  }
}

TEST(PeopleRuns, ACuriousPersonStopsAtItsDistance) {
  const RunOutput out = run_native(shipped("people/curious.yaml"), false);
  EXPECT_NEAR(out.summary.min_clearance_m, 1.5, 0.2);
}

TEST(PeopleRuns, AThreateningPersonCutsInFrontOfTheRobot) {
  const Scenario s = shipped("people/threatening.yaml");
  const RunOutput out = run_native(s, true);
  // at some point it stands ahead of the robot (x > 0) near the robot's line (|y| < 0.5)
  bool cut_in = false;
  for (const TraceRow& row : out.trace) {
    const sim::Vec2 rel = row.people_m[0] - row.position_m;
    cut_in = cut_in || (rel.x() > 1.0 && std::abs(rel.y()) < 0.5);
  }
  EXPECT_TRUE(cut_in);
  EXPECT_EQ(out.summary.contacts, 0);
}

TEST(PeopleRuns, ReactiveWalkersPassWithoutContact) {
  for (const char* name :
       {"people/social-force-pass.yaml", "people/orca-crossing.yaml", "people/crowd.yaml"}) {
    const RunOutput out = run_native(shipped(name), false);
    EXPECT_EQ(out.summary.contacts, 0) << name;
  }
}

TEST(PeopleRuns, TwoOrcaWalkersNeverTouchEachOther) {
  const RunOutput out = run_native(shipped("people/orca-crossing.yaml"), true);
  double closest = 1e9;
  for (const TraceRow& row : out.trace) {
    closest = std::min(closest, (row.people_m[0] - row.people_m[1]).norm());
  }
  EXPECT_GT(closest, 0.4);  // two 0.2 m bodies
}

TEST(PeopleRuns, NoBodyPressesMoreThanOneCentimetreInAnyShippedScenario) {
  for (const fs::path& path : all_shipped()) {
    Scenario s = load_scenario_file(path.string());
    for (auto algorithm :
         {controller::AlgorithmId::kArmFirst, controller::AlgorithmId::kBaseFirst}) {
      s.robot.algorithm = algorithm;
      const RunOutput out = run_native(s, true);
      EXPECT_GT(out.summary.min_clearance_m, -0.01) << path;
      for (const TraceRow& row : out.trace) {
        for (size_t i = 0; i < s.humans.size(); ++i) {
          for (size_t j = i + 1; j < s.humans.size(); ++j) {
            const double gap = (row.people_m[i] - row.people_m[j]).norm() - s.humans[i].radius_m -
                               s.humans[j].radius_m;
            ASSERT_GT(gap, -0.01) << path << " people " << i << ", " << j << " at " << row.t_us;
          }
          for (const sim::Box& box : s.obstacles) {
            ASSERT_GT(sim::distance_to_box(box, row.people_m[i]) - s.humans[i].radius_m, -0.01)
                << path << " person " << i << " at " << row.t_us;
          }
        }
      }
    }
  }
}

// The shipped scenarios with a reactive person.
std::vector<fs::path> shipped_reactive() {
  std::vector<fs::path> out;
  for (const fs::path& path : all_shipped()) {
    const Scenario s = load_scenario_file(path.string());
    if (std::any_of(s.humans.begin(), s.humans.end(), [](const sim::HumanSpec& h) {
          return h.model != sim::HumanModelKind::kScripted;
        })) {
      out.push_back(path);
    }
  }
  return out;
}

// Least edge-to-edge gap between two people over a trace, m.
double least_people_gap_m(const Scenario& s, const RunOutput& out) {
  double least = 1e9;
  for (const TraceRow& row : out.trace) {
    for (size_t i = 0; i < s.humans.size(); ++i) {
      for (size_t j = i + 1; j < s.humans.size(); ++j) {
        least = std::min(least, (row.people_m[i] - row.people_m[j]).norm() - s.humans[i].radius_m -
                                    s.humans[j].radius_m);
      }
    }
  }
  return least;
}

// Decisions at the default 20 Hz (people_rate_hz) against decisions at every 1 ms step,
// the finest the world can take: in every shipped reactive scenario, under both paper
// algorithms, the least robot-person clearance agrees within 5 cm (less than the 6 cm a
// person at 1.2 m/s walks in one 50 ms decision period; the largest difference seen is
// 3.4 cm, scared.yaml) and no body presses more than 1 cm into another at either rate.
// The values printed are the ones a person can compare by hand.
TEST(PeopleRuns, DecisionsAtTwentyHertzAgreeWithDecisionsEveryStep) {
  const std::vector<fs::path> files = shipped_reactive();
  ASSERT_GE(files.size(), 6u);
  for (const fs::path& path : files) {
    Scenario s = load_scenario_file(path.string());
    for (auto algorithm :
         {controller::AlgorithmId::kArmFirst, controller::AlgorithmId::kBaseFirst}) {
      s.robot.algorithm = algorithm;
      s.people_rate_hz = 20.0;
      const RunOutput slow = run_native(s, true);
      s.people_rate_hz = 1000.0;
      const RunOutput fine = run_native(s, true);
      const std::string what = path.filename().string() + " " + slow.algorithm;
      std::printf("%-28s min clearance 20 Hz %.4f m, 1 kHz %.4f m; people gap %.4f / %.4f m\n",
                  what.c_str(), slow.summary.min_clearance_m, fine.summary.min_clearance_m,
                  least_people_gap_m(s, slow), least_people_gap_m(s, fine));
      EXPECT_NEAR(slow.summary.min_clearance_m, fine.summary.min_clearance_m, 0.05) << what;
      EXPECT_GT(slow.summary.min_clearance_m, -0.01) << what;
      EXPECT_GT(fine.summary.min_clearance_m, -0.01) << what;
      if (s.humans.size() > 1) {
        EXPECT_GT(least_people_gap_m(s, slow), -0.01) << what;
        EXPECT_GT(least_people_gap_m(s, fine), -0.01) << what;
      }
    }
  }
}

TEST(PeopleRuns, AReactiveRunIsAPureFunctionOfItsInputs) {
  const Scenario s = shipped("people/crowd.yaml");
  const RunOutput a = run_native(s, true), b = run_native(s, true);
  EXPECT_TRUE(a.trace == b.trace);
  EXPECT_EQ(a.summary.min_clearance_m, b.summary.min_clearance_m);
}

}  // namespace
}  // namespace hribench::core
