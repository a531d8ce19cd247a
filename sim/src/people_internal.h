// Private to sim/: what the reactive models share (goals, the robot as they perceive it,
// behaviours). docs/people.md describes each piece.
#ifndef HRIBENCH_SIM_SRC_PEOPLE_INTERNAL_H_
#define HRIBENCH_SIM_SRC_PEOPLE_INTERNAL_H_

#include "hribench/sim/people.h"

namespace hribench::sim::detail {

/// Where a reactive person is heading now and how fast.
struct Aim {
  Vec2 point{0.0, 0.0};     ///< The goal, m.
  double speed_mps = 0;     ///< Walking speed toward it; 0 while waiting or done.
  bool stop = false;        ///< Slow down to stand at the point (last goal, before a wait).
  double stop_short_m = 0;  ///< Stand this far (centre to point) before the point, m.
};

/// Moves state.goal past reached goals and finished waits (a wait counts from when it is
/// reached) and returns the current aim from `spec.path`.
Aim path_aim(const HumanSpec& spec, PersonState& state, const Vec2& pos, int64_t t_us);

/// The velocity a person at `pos` would like to walk at toward `aim`: full speed, slowing
/// within kArrive_s of a stopping point so that it comes to rest there.
Vec2 preferred_velocity(const Aim& aim, const Vec2& pos);

/// What the active behaviour (if any) changes for this decision.
struct Effect {
  RobotAs robot_as = RobotAs::kAgent;  ///< How the robot is perceived now.
  double robot_factor = 1.0;           ///< Scale of the robot's social force.
  bool override_aim = false;           ///< `aim` replaces the path's aim.
  bool shun_robot = false;             ///< Drop the preferred velocity's part toward the robot.
  Aim aim;
};

/// Starts, keeps or ends the behaviour of `spec` (visibility: the robot within
/// behavior_dist_m edge to edge and within kFieldOfView_rad of the heading) and returns
/// its effect at this decision.
Effect behave(const HumanSpec& spec, PersonState& state, const Vec2& pos,
              const Surroundings& around);

/// Half the field of view for noticing the robot: 100 deg either side of the heading
/// (HuNavSim).
inline constexpr double kFieldOfView_rad = 100.0 * 3.14159265358979323846 / 180.0;

}  // namespace hribench::sim::detail

#endif  // HRIBENCH_SIM_SRC_PEOPLE_INTERNAL_H_
