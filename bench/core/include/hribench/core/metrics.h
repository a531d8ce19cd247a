// Safety metrics of a run (DESIGN.md section 4), computed on line from what the world does
// and what the robot is told, so native and firmware-in-the-loop runs score alike.
#ifndef HRIBENCH_CORE_METRICS_H_
#define HRIBENCH_CORE_METRICS_H_

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hribench/controller/platform.h"
#include "hribench/core/base_move.h"
#include "hribench/core/ssm.h"
#include "hribench/sim/geometry.h"
#include "hribench/sim/world.h"

namespace hribench::core {

/// The metrics of summary.json. Times in s, distances in m; nullopt is JSON null.
struct Summary {
  double duration_s = 0.0;
  double min_clearance_m = 0.0;           ///< Minimum rim-to-body clearance.
  double min_arm_clearance_m = 0.0;       ///< Minimum arm-tip-to-body clearance.
  int contacts = 0;                       ///< Episodes with clearance <= 0.
  double contact_time_s = 0.0;            ///< Time with clearance <= 0.
  std::optional<double> first_contact_s;  ///< Start of the first contact; null with none.
  double time_unsafe_s = 0.0;             ///< Time with clearance < the safe distance.
  /// Part of time_unsafe_s with the robot at rest: wheels stopped and arm upright
  /// (a person inside the safe distance whom the robot is not answering).
  double time_unsafe_at_rest_s = 0.0;
  int intrusions = 0;                            ///< Episodes with clearance < the safe distance.
  std::optional<double> reaction_latency_s;      ///< Mean, over answered intrusions.
  std::optional<double> max_reaction_latency_s;  ///< Worst answered intrusion.
  int unanswered_intrusions = 0;  ///< Intrusions with no actuator response before they ended.
  int arm_reactions = 0;          ///< Arm commands to a new non-upright pose.
  int base_moves = 0;             ///< Wheel commands to a new non-zero drive.
  double base_travel_m = 0.0;     ///< Path length of the base.
  int pings = 0;                  ///< Sensor firings.
  int missed_pings = 0;       ///< A person in the beam inside the safe distance, not reported so.
  int obstacle_contacts = 0;  ///< Episodes of the base pressed against an obstacle.
  int loops = 0;              ///< Completed passes of the algorithm's loop.
  double mean_loop_s = 0.0;   ///< Mean duration of a loop pass.

  // social navigation (docs/metrics.md): distances edge to edge, to the nearest person
  int robot_on_person_contacts = 0;  ///< Contacts the robot began: toward the person >= 0.05 m/s.
  int person_on_robot_contacts = 0;  ///< Contacts a person began: toward the robot >= 0.05 m/s.
  double intimate_space_time_pct = 0.0;  ///< % of the run with clearance < 0.45 m.
  double personal_space_time_pct = 0.0;  ///< % of the run with clearance in [0.45, 1.2) m.
  double social_space_time_pct = 0.0;    ///< % of the run with clearance in [1.2, 3.6) m.
  double danger_frequency = 0.0;         ///< Share of the run (0..1) with clearance < 0.2 m.
  /// Least clearance / closing speed over the run, s; null when no person ever closed in.
  std::optional<double> min_time_to_collision_s;
  double path_length_m = 0.0;         ///< The robot's path, summed from its positions.
  double time_not_moving_s = 0.0;     ///< Time below 0.001 m/s and 0.01 rad/s.
  std::vector<double> avg_speed_mps;  ///< Each person's distance walked / duration, m/s.

  // speed and separation monitoring (ssm.h, docs/ssm.md)
  double min_ssm_margin_m = 0.0;      ///< Least clearance - S_p over the run.
  double ssm_violation_time_s = 0.0;  ///< Time with clearance < S_p.
  double ssm_reaction_time_s = 0.0;   ///< T_r at the end: the longest loop pass, s.
};

/// One actuator command, for events.csv and the native-versus-firmware referee.
struct ActuatorEvent {
  int64_t t_us = 0;
  enum class Kind { kArm, kBase } kind = Kind::kArm;
  controller::ArmPose arm{90, 90};            ///< kArm: the pose.
  int8_t drive[controller::kNumWheels] = {};  ///< kBase: the wheel commands.
};

/// A missed ping: a person in the beam inside the safe distance, not reported so (the
/// summary's missed_pings counts these; missed_pings.csv and the replay list them).
struct MissedPing {
  int64_t t_us = 0;                        ///< When the module sensed, µs.
  int sensor = 0;                          ///< Sensor index, 0-based (s1 is 0).
  double person_range_m = 0.0;             ///< The nearest person in the cone, m.
  std::optional<double> reported_range_m;  ///< What the module reported; nullopt: no echo.
};

/// Accumulates the metrics; call on_step after every physics step.
class Metrics {
 public:
  /// `ssm` sets the terms of the separation check (defaults: SsmSpec's).
  Metrics(const sim::WorldModel& model, double safe_distance_m, const SsmSpec& ssm = {});

  /// A long step over which the robot's velocity varied, as the reference's own steps inside
  /// it moved the robot (the adaptive world step moves it in them, step_as_reference).
  struct ReferenceSteps {
    sim::Vec2 last_from_m{0.0, 0.0};  ///< Where the robot was at the last one's start.
    int64_t last_dt_us = 0;           ///< The last one's length, us.
    int64_t still_us = 0;             ///< How long of them the robot stood (robot_still).
  };
  /// After a physics step that ended at state.t_us and lasted dt_us. For a long step with
  /// `steps` (nullptr: none), the samples taken at its end (the time to collision, the
  /// separation margin, who moved into a contact) take the robot's velocity over the last
  /// reference step, as the reference's own step ending there does, and the time not moving
  /// is `steps->still_us`, as the reference counts it step by step.
  void on_step(const sim::WorldState& state, int64_t dt_us, const ReferenceSteps* steps = nullptr);
  /// The robot counts as not moving (time_not_moving_s) below these speeds, m/s and rad/s:
  /// HuNavSim's thresholds.
  static constexpr double kStillMps = 0.001;
  static constexpr double kStillRadps = 0.01;
  /// The mean velocity, m/s, of a step of dt_us from from_m to to_m: exactly 0 when the point
  /// did not move (or dt_us is 0), without the division then. Here, as robot_still, to be
  /// inlined into on_step's own arithmetic.
  static sim::Vec2 step_velocity_mps(const sim::Vec2& from_m, const sim::Vec2& to_m,
                                     int64_t dt_us) {
    const double dt_s = static_cast<double>(dt_us) * 1e-6;
    const double inv_dt = dt_s > 0.0 ? 1.0 / dt_s : 0.0;
    return to_m != from_m ? sim::Vec2((to_m - from_m) * inv_dt) : sim::Vec2(0.0, 0.0);
  }
  /// Whether a step of dt_us that moved the robot from (from_m, from_heading_rad) to (to_m,
  /// to_heading_rad) counts as not moving. Defined here to be inlined into on_step's own
  /// velocity arithmetic (the same expressions, so the same values, worked out once).
  static bool robot_still(const sim::Vec2& from_m, double from_heading_rad, const sim::Vec2& to_m,
                          double to_heading_rad, int64_t dt_us) {
    const double dt_s = static_cast<double>(dt_us) * 1e-6;
    const double inv_dt = dt_s > 0.0 ? 1.0 / dt_s : 0.0;
    const bool moved = to_m != from_m;
    const sim::Vec2 v_mps = step_velocity_mps(from_m, to_m, dt_us);
    const double turn_radps = to_heading_rad == from_heading_rad
                                  ? 0.0
                                  : sim::wrap_angle_rad(to_heading_rad - from_heading_rad) * inv_dt;
    return dt_s > 0.0 && (!moved || v_mps.norm() < kStillMps) && std::abs(turn_radps) < kStillRadps;
  }
  /// Sensor `sensor` (0-based) sensed at t_us and gave `ping`.
  void on_ping(const sim::Ping& ping, int sensor, int64_t t_us);
  /// The wheels were commanded (every call, even when unchanged).
  void on_wheels(const int8_t drive[controller::kNumWheels], int64_t t_us);
  /// The arm was commanded.
  void on_arm(controller::ArmPose pose, int64_t t_us);
  /// A pass of the algorithm's loop ended.
  void on_loop(int64_t duration_us);
  /// How far a person's rim-to-body clearance `edge_m` may change, m, before a metric's
  /// threshold (contact, danger, the proxemic zones, the safe distance, the sign of the
  /// separation margin for any robot speed toward the person in [0, robot_max_mps]) is
  /// crossed; 0 while the reaction time T_r still grows (no loop pass ended yet) and when
  /// the margin's sign is not the same over that speed range. The adaptive world step
  /// stays inside it. robot_max_mps defaults to 0: the robot at rest. A caller that needs
  /// the way only below `enough_m` (m, default +inf) gets it exactly there and otherwise
  /// some value at least enough_m (the margin at speed is not worked out where the one at
  /// rest is enough_m below 0 already).
  double threshold_gap_m(double edge_m, int64_t t_us, double robot_max_mps = 0.0,
                         double enough_m = std::numeric_limits<double>::infinity()) const;
  /// The separation margin, m, of a person at rim-to-body clearance `edge_m` from a robot
  /// moving toward it at `robot_toward_mps`, at time t_us: edge - S_p (as the steps charge).
  double separation_margin_m(double edge_m, double robot_toward_mps, int64_t t_us) const;
  /// The least separation margin, m, over the people of `state` with the robot moving at
  /// `robot_v` (m/s, world frame), as a step ending in `state` charges it; +inf with nobody.
  double separation_margin_m(const sim::WorldState& state, sim::Vec2 robot_v) const;
  /// The least clearance, arm clearance and separation margin over a step of the adaptive
  /// world step (called after on_step for that step): a long step's own minimum, between
  /// its ends, which sampling at the ends would miss. A margin of +inf (nobody) is none;
  /// so is a time to collision `ttc_s` of +inf (nobody closing in between the ends).
  void observe_between(double clearance_m, double arm_clearance_m, double margin_m,
                       double ttc_s = std::numeric_limits<double>::infinity());
  /// Closes open episodes at the end of the run.
  Summary finish(const sim::WorldState& state);

  const std::vector<ActuatorEvent>& events() const { return events_; }
  /// Every missed ping so far, in time order.
  const std::vector<MissedPing>& missed_pings() const { return missed_; }
  /// Clearance after the last on_step (or at the start).
  double clearance_m() const { return clearance_m_; }
  /// The least arm clearance of the run so far (summary's min_arm_clearance_m), m.
  double min_arm_clearance_m() const { return s_.min_arm_clearance_m; }
  /// The least time to collision of the run so far (summary's min_time_to_collision_s), s;
  /// +inf while nobody has closed in.
  double min_time_to_collision_s() const {
    return s_.min_time_to_collision_s.value_or(std::numeric_limits<double>::infinity());
  }
  /// Clearance - S_p of the nearest-to-violation person after the last on_step, m.
  double ssm_margin_m() const { return ssm_margin_m_; }
  /// T_r now: the longest loop pass completed so far; before the first ends, the time
  /// since the start (the first pass has taken at least that long), s.
  double reaction_time_s(int64_t t_us) const;
  /// The same T_r in microseconds.
  int64_t reaction_time_us(int64_t t_us) const {
    return longest_loop_us_ >= 0 ? longest_loop_us_ : t_us;
  }

 private:
  /// The step that ended in `state`, from the clearances and from_base_ that on_step (or
  /// the constructor) has just set for it; `steps` as on_step's (nullptr: none).
  void observe(const sim::WorldState& state, int64_t dt_us, const ReferenceSteps* steps = nullptr);
  /// The motion metrics and the separation check of the step that ended in `state`, with
  /// each person from the base in that state (from_base_ and its least edge clearance_m_,
  /// as on_step or the constructor set them); sets the attribution flags of a contact
  /// starting now.
  void observe_motion(const sim::WorldState& state, int64_t dt_us, const ReferenceSteps* steps);
  void response(int64_t t_us);
  /// Whether the arm clearance of `state`, whose people from the base on_step has just
  /// taken (from_base_, clearance_m_), may be below the run's least so far; when not, it is
  /// not worked out.
  bool arm_may_lower_min(const sim::WorldState& state) const;
  /// The separation's head (SsmModel::head) for T_r at t_us, taken again only when T_r
  /// changes: every person at every step asks for S_p at the same T_r.
  const SsmModel::Head& ssm_head(int64_t t_us) const;
  /// The separation margin, m, edge - S_p, with the head of the step's T_r: the one
  /// expression separation_margin_m and the passes that share a head lookup use.
  double margin_at(const SsmModel::Head& head, double edge_m, double robot_toward_mps) const {
    return edge_m - ssm_.total_m(head, robot_toward_mps, edge_m);
  }

  const sim::WorldModel& model_;
  double safe_m_;
  Summary s_;
  double clearance_m_;
  bool in_contact_ = false, in_unsafe_ = false, answered_ = false, blocked_ = false;
  int64_t unsafe_since_us_ = 0;
  double latency_sum_s_ = 0.0;
  int answered_count_ = 0;
  int64_t loop_sum_us_ = 0;
  controller::ArmPose arm_{90, 90};
  int8_t drive_[controller::kNumWheels] = {0, 0, 0};
  BaseMoveCounter base_move_;  ///< What a base move is (base_move.h).
  std::vector<ActuatorEvent> events_;
  std::vector<MissedPing> missed_;

  // motion: the previous step's poses, for velocities from successive positions
  SsmModel ssm_;
  mutable SsmModel::Head ssm_head_;       ///< ssm_head's memo,
  mutable int64_t ssm_head_t_r_us_ = -1;  ///< for this T_r, us (-1: none yet).
  sim::Vec2 last_robot_m_{0.0, 0.0};
  double last_heading_rad_ = 0.0;
  std::vector<sim::Vec2> last_people_m_;
  std::vector<double> walked_m_;  ///< Each person's distance so far.
  /// Each person from the base at the last step (sim::clearance_m's), which observe() reads.
  std::vector<sim::PersonFromBase> from_base_;
  double ssm_margin_m_ = 0.0;
  int64_t longest_loop_us_ = -1;                     ///< -1: no pass completed yet.
  bool robot_began_ = false, person_began_ = false;  ///< Who moved in at a contact's start.
  // times are summed in whole microseconds and become seconds only in finish(): a sum of
  // doubles would depend on how the run was cut into steps (the adaptive step's long steps
  // against the reference's 1 ms ones) and print as 13.215999999998145 for 13.216 s
  int64_t contact_us_ = 0, unsafe_us_ = 0, unsafe_at_rest_us_ = 0, not_moving_us_ = 0;
  int64_t ssm_violation_us_ = 0;
  int64_t intimate_us_ = 0, personal_us_ = 0, social_us_ = 0, danger_us_ = 0;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_METRICS_H_
