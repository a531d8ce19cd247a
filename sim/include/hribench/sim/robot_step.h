// The robot's half of sim::step, apart: what a long world step that must end in the
// reference grid's own robot state calls once per reference step (core's WorldDriver).
#ifndef HRIBENCH_SIM_ROBOT_STEP_H_
#define HRIBENCH_SIM_ROBOT_STEP_H_

#include <cstdint>

#include "hribench/sim/world.h"

namespace hribench::sim {

/// sim::step's robot half: the motors, the base's pose (stopped by obstacles and by the
/// people where s places them) and the servos over dt_us; s.t_us and the people are left
/// as they are. sim::step is this, then the clock and step_people.
void step_robot(const WorldModel& model, WorldState& s, int64_t dt_us);

/// The arm tip relative to the base centre in the robot's frame (x forward), m, for servo
/// angles in degrees: what arm_tip rotates into the world. Its length is at most
/// platform.arm_length_m.
Vec2 arm_tip_body_m(const WorldModel& model, double servo1_deg, double servo2_deg);

/// Rotates the robot-frame vector v into the world frame by heading_rad (a heading, rad;
/// s.heading_rad for the robot's own frame): what arm_tip does to arm_tip_body_m. Its cosine
/// and sine are taken through s's memo, so a caller that rotates many vectors by one heading
/// computes them once.
Vec2 to_world(const WorldState& s, double heading_rad, const Vec2& v);

/// sim::step's servo half: servo1_deg and servo2_deg slew toward s's commands by at most
/// the servo speed times dt_us (a jammed servo of s holds, a slow one slews at its own
/// rate). A long step that must end with the servo angles the 1 ms reference reaches calls
/// this once per reference step.
void slew_servos(const WorldModel& model, const WorldState& s, double& servo1_deg,
                 double& servo2_deg, int64_t dt_us);

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_ROBOT_STEP_H_
