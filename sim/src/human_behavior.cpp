// HuNavSim's behaviours (regular, impassive, surprised, curious, scared, threatening) as
// changes to what a social-force person aims at and how it perceives the robot.
// docs/people.md gives each one's rule and its source.
#include <algorithm>
#include <cmath>

#include "people_internal.h"

namespace hribench::sim::detail {
namespace {

// How far curious and threatening people notice the robot, m (HuNavSim's surprised
// distance, so that they have room to walk up to their own distance).
constexpr double kNoticeRange_m = 4.0;

double angle_between(double a_rad, double b_rad) {
  return std::abs(wrap_angle_rad(a_rad - b_rad));
}

}  // namespace

Effect behave(const HumanSpec& spec, PersonState& st, const Vec2& pos, const Surroundings& around) {
  Effect e;
  e.robot_as = spec.robot_as;
  if (spec.behavior == Behavior::kRegular) return e;
  if (spec.behavior == Behavior::kImpassive) {
    e.robot_as = RobotAs::kObstacle;
    return e;
  }
  const Vec2 to_robot = around.robot.position_m - pos;
  const double centre_m = to_robot.norm();
  const double clearance_m = centre_m - around.robot.radius_m - spec.radius_m;
  const double dist_m = st.behavior_dist_m;
  // curious and threatening people act at their distance but notice the robot farther off
  const bool approaches =
      spec.behavior == Behavior::kCurious || spec.behavior == Behavior::kThreatening;
  const double notice_m = approaches ? std::max(dist_m, kNoticeRange_m) : dist_m;
  const bool near = clearance_m <= notice_m;

  // start when the robot is seen: near, and within the field of view of the heading
  if (st.behavior_since_us < 0 && !st.behavior_spent && near) {
    const double bearing = std::atan2(to_robot.y(), to_robot.x());
    if (angle_between(bearing, st.heading_rad) <= kFieldOfView_rad)
      st.behavior_since_us = around.t_us;
  }
  if (st.behavior_since_us < 0) return e;
  // end after duration_s, or once the robot is out of reach (scared people run past dist)
  const bool expired =
      around.t_us - st.behavior_since_us >= std::llround(st.behavior_duration_s * 1e6);
  const bool gone = clearance_m > notice_m + (spec.behavior == Behavior::kScared ? dist_m : 0.5);
  if (expired || gone) {
    st.behavior_since_us = -1;
    if (spec.behavior_once) st.behavior_spent = true;
    return e;
  }

  switch (spec.behavior) {
    case Behavior::kSurprised:
      // stand and face the robot
      e.override_aim = true;
      e.aim = {pos, 0.0, true, 0.0};
      if (centre_m > 1e-9) st.heading_rad = std::atan2(to_robot.y(), to_robot.x());
      break;
    case Behavior::kCurious:
      // walk up to the robot, stop at dist edge to edge, and feel no repulsion from it
      e.override_aim = true;
      e.aim = {around.robot.position_m, st.desired_speed_mps, true,
               dist_m + around.robot.radius_m + spec.radius_m};
      e.robot_factor = 0.0;
      break;
    case Behavior::kScared:
      e.robot_factor = kScaredFactor;
      e.shun_robot = true;
      if (e.robot_as == RobotAs::kIgnored) e.robot_as = RobotAs::kAgent;
      break;
    case Behavior::kThreatening: {
      // aim at the point dist ahead of the robot's rim, and do not shy from the robot
      const Vec2 ahead =
          around.robot.position_m +
          (around.robot.radius_m + spec.radius_m + dist_m) * unit(around.robot_heading_rad);
      e.override_aim = true;
      e.aim = {ahead, st.desired_speed_mps, true, 0.0};
      e.robot_factor = 0.0;
      break;
    }
    default:
      break;
  }
  return e;
}

}  // namespace hribench::sim::detail
