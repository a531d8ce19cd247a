// The crowd both the people benchmark (people_benchmark.cpp) and the people fidelity test
// (tests/core/people_step_fidelity_test.cpp) run: reactive people in lanes across a walled
// room past the robot.
#ifndef HRIBENCH_BENCHMARKS_CROWD_SCENARIO_H_
#define HRIBENCH_BENCHMARKS_CROWD_SCENARIO_H_

#include "hribench/core/scenario.h"

namespace hribench::core {

/// A 60 s scenario with n people of `model` walking back and forth (four times) across a
/// 10 m x 6 m room in lanes, neighbours opposite ways, at 1.2 m/s (social force) or 1.0 m/s
/// (ORCA), the robot at the centre running `algorithm` (base-first by default). Without
/// `clear` the lanes are spread evenly from -2.5 to 2.5 m, through the robot; with it, they
/// are 1.3 to 2.5 m to either side of the robot (its rim 0.85 m or more from a body, beyond
/// the 0.5 m safe distance) and 0.3 m or more from the walls.
inline Scenario crowd_scenario(
    int n, sim::HumanModelKind model, bool clear,
    controller::AlgorithmId algorithm = controller::AlgorithmId::kBaseFirst) {
  Scenario s;
  s.name = "crowd";
  s.duration_s = 60.0;
  s.robot.algorithm = algorithm;
  for (int i = 0; i < n; ++i) {
    sim::HumanSpec h;
    double y = -2.5 + 5.0 * (i + 0.5) / n;
    if (clear) {
      // half the lanes on each side, evenly from 1.3 to 2.5 m out
      const int side = n / 2 > 0 ? n / 2 : 1, k = i % side;
      const double out = side > 1 ? 1.3 + 1.2 * k / (side - 1) : 1.9;
      y = i < side ? -out : out;
    }
    const double x = i % 2 == 0 ? -4.5 : 4.5;
    h.start = {x, y};
    h.model = model;
    h.desired_speed_mps = model == sim::HumanModelKind::kOrca ? 1.0 : 1.2;
    sim::Leg there, back;
    there.target = {-x, y};
    back.target = {x, y};
    for (int k = 0; k < 4; ++k) {
      h.path.push_back(there);
      h.path.push_back(back);
    }
    s.humans.push_back(h);
  }
  s.obstacles.push_back({{-6.0, 3.0}, {6.0, 3.2}});
  s.obstacles.push_back({{-6.0, -3.2}, {6.0, -3.0}});
  return s;
}

}  // namespace hribench::core

#endif  // HRIBENCH_BENCHMARKS_CROWD_SCENARIO_H_
