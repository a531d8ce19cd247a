// The comparison both fidelity tests make (step_fidelity_test.cpp, scripted people;
// people_step_fidelity_test.cpp, reactive people): a run in the adaptive world step
// against the same run on the fixed 1 ms reference grid (docs/performance.md).
#ifndef HRIBENCH_TESTS_CORE_STEP_FIDELITY_H_
#define HRIBENCH_TESTS_CORE_STEP_FIDELITY_H_

#include <algorithm>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "hribench/core/runner.h"

namespace hribench::core::step_fidelity {

/// Runs `s` natively in `mode` (traced when `trace`).
inline RunOutput run_as(Scenario s, StepMode mode, bool trace = false) {
  s.step_mode = mode;
  return run_native(s, trace);
}

/// How far the adaptive step's least time to collision may be from the reference's: 2 ms,
/// or 0.1 % of it when larger, s. A long step while a wheel spins up measures the closing
/// speed over up to 10 ms where the reference measures it over its last 1 ms (a few ms at
/// a time to collision of 8 s); at rest the two agree to rounding.
inline double ttc_tolerance_s(double ttc_s) {
  return std::max(2e-3, 1e-3 * ttc_s);
}

/// Adds a failure naming `what` for each way the adaptive run `fast` left the reference
/// run `ref`: the same pings, loops, actuator commands at the same microseconds and missed
/// pings (with their reported ranges); the least clearances and ssm margin within 1 mm,
/// the contact, unsafe and ssm violation times and the first contact within 2 ms, the
/// least time to collision within ttc_tolerance_s, the robot's path length within 1 mm
/// and every person's mean speed within 1 mm/s.
inline void expect_faithful(const RunOutput& ref, const RunOutput& fast, const std::string& what) {
  SCOPED_TRACE(what);
  const Summary &a = ref.summary, &b = fast.summary;
  EXPECT_EQ(a.pings, b.pings);
  EXPECT_EQ(a.loops, b.loops);
  ASSERT_EQ(ref.events.size(), fast.events.size());
  for (size_t i = 0; i < ref.events.size(); ++i) {
    const ActuatorEvent &x = ref.events[i], &y = fast.events[i];
    EXPECT_EQ(x.t_us, y.t_us) << "event " << i;
    EXPECT_EQ(x.kind, y.kind) << "event " << i;
    EXPECT_EQ(x.arm, y.arm) << "event " << i;
    EXPECT_EQ(0, std::memcmp(x.drive, y.drive, sizeof x.drive)) << "event " << i;
  }
  ASSERT_EQ(ref.missed_pings.size(), fast.missed_pings.size());
  for (size_t i = 0; i < ref.missed_pings.size(); ++i) {
    EXPECT_EQ(ref.missed_pings[i].t_us, fast.missed_pings[i].t_us);
    EXPECT_EQ(ref.missed_pings[i].sensor, fast.missed_pings[i].sensor);
    EXPECT_EQ(ref.missed_pings[i].reported_range_m, fast.missed_pings[i].reported_range_m);
  }
  EXPECT_NEAR(a.min_clearance_m, b.min_clearance_m, 1e-3);
  EXPECT_NEAR(a.min_arm_clearance_m, b.min_arm_clearance_m, 1e-3);
  EXPECT_EQ(a.contacts, b.contacts);
  EXPECT_NEAR(a.contact_time_s, b.contact_time_s, 2e-3);
  EXPECT_EQ(a.first_contact_s.has_value(), b.first_contact_s.has_value());
  if (a.first_contact_s && b.first_contact_s) {
    EXPECT_NEAR(*a.first_contact_s, *b.first_contact_s, 2e-3);
  }
  EXPECT_EQ(a.intrusions, b.intrusions);
  EXPECT_NEAR(a.time_unsafe_s, b.time_unsafe_s, 2e-3);
  EXPECT_NEAR(a.ssm_violation_time_s, b.ssm_violation_time_s, 2e-3);
  EXPECT_NEAR(a.min_ssm_margin_m, b.min_ssm_margin_m, 1e-3);
  // the least time to collision: the reference samples it at its 1 ms step ends, a long
  // step finds its minimum between its ends (the closed form of a straight approach)
  EXPECT_EQ(a.min_time_to_collision_s.has_value(), b.min_time_to_collision_s.has_value());
  if (a.min_time_to_collision_s && b.min_time_to_collision_s) {
    EXPECT_NEAR(*a.min_time_to_collision_s, *b.min_time_to_collision_s,
                ttc_tolerance_s(*a.min_time_to_collision_s));
  }
  EXPECT_NEAR(a.path_length_m, b.path_length_m, 1e-3);
  ASSERT_EQ(a.avg_speed_mps.size(), b.avg_speed_mps.size());
  for (size_t h = 0; h < a.avg_speed_mps.size(); ++h) {
    EXPECT_NEAR(a.avg_speed_mps[h], b.avg_speed_mps[h], 1e-3) << "person " << h;
  }
}

}  // namespace hribench::core::step_fidelity

#endif  // HRIBENCH_TESTS_CORE_STEP_FIDELITY_H_
