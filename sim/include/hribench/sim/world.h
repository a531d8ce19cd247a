// The mutable state of a simulated world and the functions that advance and sense it.
#ifndef HRIBENCH_SIM_WORLD_H_
#define HRIBENCH_SIM_WORLD_H_

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "hribench/controller/platform.h"
#include "hribench/sim/geometry.h"
#include "hribench/sim/kinematics.h"
#include "hribench/sim/people.h"
#include "hribench/sim/sonar.h"
#include "hribench/sim/world_model.h"

namespace hribench::sim {

/// Actuator faults in force, set by the bench's fault layer (bench/core faults.h) before a
/// step; all healthy by default, and a healthy state takes the same arithmetic as before.
struct ActuatorFaults {
  /// How a wheel's motor acts: driven (healthy), free (motor off: the wheel turns with
  /// the base) or locked (stalled: the wheel cannot turn along its drive direction).
  enum class Wheel : uint8_t { kDriven, kFree, kLocked };
  std::array<Wheel, controller::kNumWheels> wheel{};  ///< Per wheel, 0-based.
  /// Commanded speed multiplier per wheel: a weak motor's factor, -1 when reversed.
  std::array<double, controller::kNumWheels> drive_gain{1.0, 1.0, 1.0};
  std::array<bool, 2> servo_jammed{};       ///< A jammed servo holds its angle.
  std::array<double, 2> servo_speed_dps{};  ///< > 0: a slow servo's slew rate, deg/s.
  /// Whether anything is faulted (the fast path of step skips the fault code otherwise).
  bool any = false;
};

/// Everything that changes during a run. Made by make_state, advanced by step.
struct WorldState {
  int64_t t_us = 0;                                           ///< Simulated time since start, us.
  Vec2 position{0.0, 0.0};                                    ///< Robot centre, world frame, m.
  double heading_rad = 0.0;                                   ///< Robot heading, rad CCW from +x.
  std::array<int8_t, controller::kNumWheels> drive{0, 0, 0};  ///< Commands in [-100, 100].
  WheelSpeeds wheel_mps{0.0, 0.0, 0.0};                       ///< Actual wheel speeds, m/s.
  double servo1_deg = 90.0, servo2_deg = 90.0;                ///< Actual servo angles.
  double servo1_cmd_deg = 90.0, servo2_cmd_deg = 90.0;        ///< Commanded angles.
  std::vector<Vec2> humans;                                   ///< People's positions at t_us.
  std::vector<size_t> human_hint;     ///< Segment cache for HumanTrack::position_at.
  std::vector<PersonState> people;    ///< Each person's state besides the position.
  Vec2 robot_prev_m{0.0, 0.0};        ///< Robot centre before the last step (people's view).
  Vec2 robot_velocity_mps{0.0, 0.0};  ///< Robot velocity over the last step, m/s.
  int64_t people_decide_us = 0;       ///< When reactive people next choose a velocity.
  std::vector<Body> people_view;      ///< Scratch: the people as they perceive each other.
  bool blocked = false;               ///< The last step was stopped by an obstacle.
  double travel_m = 0.0;              ///< Path length of the robot so far.
  std::mt19937_64 rng;                ///< The run's one random stream (sensor noise, dropout).
  ActuatorFaults faults;              ///< Motor and servo faults in force (none by default).

  /// Memo of trigonometry that only changes when the servos or the heading do (most
  /// steps): the arm tip in the robot frame and the heading's cosine and sine. Keyed by
  /// the values it was computed from, so writing the fields above directly stays correct.
  struct Memo {
    double servo1_deg = -1.0, servo2_deg = -1.0;
    Vec2 tip_body_m{0.0, 0.0};
    double tip_reach_m = 0.0;  ///< |tip_body_m|: the tip's distance from the base's axis.
    double heading_rad = NAN, cos_heading = 1.0, sin_heading = 0.0;
    /// A lagging wheel's decay exp(-dt / tau) over a step, keyed by dt and tau, s: the
    /// grid's steps are all of one length, so a spin-up takes one exp() instead of one a step.
    double lag_dt_s = NAN, lag_tau_s = NAN, lag_decay = 1.0;
    /// The wheels' target speeds, m/s, for the drive `targets_drive` (wheel_targets_mps);
    /// -128 at first, which no drive is (drives are clamped to [-100, 100]).
    std::array<int8_t, controller::kNumWheels> targets_drive{-128, -128, -128};
    WheelSpeeds targets_mps{0.0, 0.0, 0.0};
    /// Each sensor's beam directions (sim::ping), keyed by its bearing and half angle,
    /// rad: a standing robot's pings need no trigonometry.
    std::array<double, controller::kNumSensors> beam_bearing_rad{NAN, NAN, NAN, NAN, NAN, NAN};
    std::array<double, controller::kNumSensors> beam_half_rad{NAN, NAN, NAN, NAN, NAN, NAN};
    std::array<BeamDirections, controller::kNumSensors> beam{};
  };
  mutable Memo memo;
};

/// A fresh state at t = 0 for `model`, with the run's random stream seeded by `seed`.
WorldState make_state(const WorldModel& model, uint64_t seed);

/// One physics step of dt_us: motors, base pose, servos, then people at the new time.
void step(const WorldModel& model, WorldState& state, int64_t dt_us);

/// Advances the world by dt_us, in steps of at most model.max_step_s.
void advance(const WorldModel& model, WorldState& state, int64_t dt_us);

/// Each wheel's target speed, m/s, for the state's drive (sim::wheel_target_mps at the
/// platform's top speed and deadband, before any fault), worked out again only when the
/// drive changes (state.memo, for the state's one model).
const WheelSpeeds& wheel_targets_mps(const WorldModel& model, const WorldState& state);

/// Arm tip position, world frame, m.
Vec2 arm_tip(const WorldModel& model, const WorldState& state);
/// The arm tip, world frame, m, with the state's servo angles on a base at `position_m`
/// facing `heading_rad`: where the tip was at an earlier pose the servos held over.
Vec2 arm_tip(const WorldModel& model, const WorldState& state, const Vec2& position_m,
             double heading_rad);
/// How far the arm's tip lies from the base's centre, horizontally, m: at most the arm's
/// length, 0 upright.
double arm_reach_m(const WorldModel& model, const WorldState& state);

/// Tilt of the arm from vertical for servo angles, rad.
double arm_tilt_rad(double servo1_deg, double servo2_deg);

/// The beam of sensor k (0-based) in the current state.
Beam sensor_beam(const WorldModel& model, const WorldState& state, int k);

/// Result of one ping.
struct Ping {
  std::optional<double> true_range_m;   ///< Nearest target in the cone, before imperfections.
  std::optional<double> human_range_m;  ///< Nearest person in the cone, before imperfections.
  std::optional<double> range_m;        ///< What the module reports (quantised, noisy).
  int64_t echo_us = 0;                  ///< Echo high time the board measures.
  int64_t duration_us = 0;              ///< Trigger to echo fall: the time the ping blocks.
};

/// Senses with sensor k at the current instant. Draws three numbers from state.rng on
/// every ping, whether or not noise or dropout is on, so changing one of them does not
/// shift the other's stream (paired comparisons).
Ping ping(const WorldModel& model, WorldState& state, int k);

/// Rim-to-body clearance of the nearest person (DESIGN.md section 4), m; +inf with nobody.
double clearance_m(const WorldModel& model, const WorldState& state);

/// Where a person stands from the base: the rim-to-body clearance, m (centre distance less
/// both radii), and the unit vector from the base centre toward the person's (zero when the
/// centres coincide).
struct PersonFromBase {
  double edge_m = 0.0;
  Vec2 toward{0.0, 0.0};
};
/// Person h from the base in `state`; its edge_m is the term clearance_m takes, to the bit.
PersonFromBase person_from_base(const WorldModel& model, const WorldState& state, size_t h);
/// clearance_m that also writes each person from the base into `out` (one per person, in
/// the model's order): the same least, from the same roots.
double clearance_m(const WorldModel& model, const WorldState& state, std::span<PersonFromBase> out);

/// Arm-tip-to-body clearance of the nearest person, m; +inf with nobody.
double arm_clearance_m(const WorldModel& model, const WorldState& state);

/// Whether the robot disc touches any obstacle.
bool touches_obstacle(const WorldModel& model, const Vec2& position);

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_WORLD_H_
