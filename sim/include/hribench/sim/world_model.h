// The const description of a simulated world: platform constants, sensors, people and
// obstacles. One WorldModel serves any number of runs (each has its own WorldState).
#ifndef HRIBENCH_SIM_WORLD_MODEL_H_
#define HRIBENCH_SIM_WORLD_MODEL_H_

#include <vector>

#include "hribench/sim/geometry.h"

namespace hribench::sim {

/// Platform constants; defaults and their sources are in DESIGN.md section 3 and
/// docs/platform.md.
struct PlatformSpec {
  double base_radius_m = 0.25;   ///< Rim radius: the 50 cm ABS plate.
  double wheel_radius_m = 0.20;  ///< Centre to wheel contact (assumption, not in the paper).
  double top_speed_mps =
      0.2045;                    ///< Base speed on a Table I primitive, least squares on Table III.
  double spin_up_tau_s = 0.079;  ///< First-order motor lag when speeding up (Table III intercept).
  double spin_down_tau_s =
      0.0;  ///< Lag when slowing down or stopping; 0: the L293D brakes at once.
  /// Drive magnitude, percent of full drive, up to which a wheel stands (motor_model.h).
  /// An assumption until calibrated (docs/platform.md): [0, 90].
  double motor_deadband_pct = 20.0;
  double arm_length_m = 0.21;        ///< Servo 2 to arm tip.
  double footprint_radius_m = 0.15;  ///< The tip must stay over this radius (30 cm diameter).
  double servo_speed_dps = 300.0;    ///< MG995 at 4.8 V: 0.20 s per 60 deg.

  /// Largest tilt from vertical that keeps the tip over the footprint, rad:
  /// asin(footprint / arm length) = 45.6 deg by default.
  double max_tilt_rad() const;

  /// Field-by-field equality.
  bool operator==(const PlatformSpec&) const = default;
};

/// HC-SR04 ring: geometry, physics and imperfections.
struct SonarSpec {
  double ring_radius_m = 0.25;  ///< Sensors sit on the rim.
  double cone_deg = 30.0;       ///< Full beam angle.
  double min_range_m = 0.02;    ///< Closer targets read as this.
  double max_range_m = 4.00;    ///< Farther targets give no echo (paper's "2400 cm" is a typo).
  double resolution_m = 0.003;  ///< Readings are multiples of this.
  double temperature_c = 20.0;  ///< Air temperature: c = 331.3 sqrt(1 + T/273.15) m/s.
  double noise_sd_m = 0.0;      ///< Gaussian range noise, m.
  double dropout_prob = 0.0;    ///< Chance that a ping hears nothing, in [0, 1].
  double no_echo_s = 0.038;     ///< Echo pulse the module gives when it hears nothing.
  double trigger_s = 10e-6;     ///< Trigger pulse width.
  double burst_s = 200e-6;      ///< From trigger end to echo rise: 8 cycles at 40 kHz.

  /// Field-by-field equality.
  bool operator==(const SonarSpec&) const = default;
};

/// One leg of a scripted path: walk to `target` at `speed_mps`, or stand for `wait_s`.
struct Leg {
  bool is_wait = false;    ///< True: a wait leg.
  Vec2 target{0.0, 0.0};   ///< go: [x, y], m.
  double speed_mps = 0.0;  ///< speed_mps: > 0 for a go leg.
  double wait_s = 0.0;     ///< wait_s: >= 0 for a wait leg.

  /// Field-by-field equality.
  bool operator==(const Leg&) const = default;
};

/// How a person chooses where to walk (docs/people.md).
enum class HumanModelKind {
  kScripted,     ///< "scripted": the path's legs at their speeds, ignoring everything.
  kSocialForce,  ///< "social-force": Moussaid-Helbing 2009 forces, as in lightsfm.
  kOrca,         ///< "orca": optimal reciprocal collision avoidance (van den Berg 2011).
};

/// How a reactive person perceives the robot.
enum class RobotAs {
  kAgent,     ///< "agent": another walker, with its velocity (default).
  kObstacle,  ///< "obstacle": a static disc.
  kIgnored,   ///< "ignored": not at all (CrowdNav's invisible robot).
};

/// HuNavSim's behaviours on top of the social force model (docs/people.md).
enum class Behavior {
  kRegular,      ///< Walks its path, avoiding the robot as robot_as says.
  kImpassive,    ///< Treats the robot as an obstacle, whatever robot_as says.
  kSurprised,    ///< Stops and faces the robot.
  kCurious,      ///< Walks up to the robot and stops at behavior_dist_m.
  kScared,       ///< Keeps away: the robot's repulsion times kScaredFactor.
  kThreatening,  ///< Cuts in front of the robot, behavior_dist_m ahead of it.
};

/// How one of a person's numbers is drawn at the start of each run from the run's seeded
/// stream (WorldState::rng), as HuNavSim's random_normal and random_uniform behaviour
/// configurations do (docs/people.md, "Drawn parameters"). kFixed: not drawn.
struct Spread {
  enum class Kind : uint8_t {
    kFixed,    ///< The number as written.
    kNormal,   ///< normal: {mean, std, min, max}: mean + std * N(0, 1), clamped to [min, max].
    kUniform,  ///< uniform: [lo, hi]: uniform in [lo, hi).
  };
  Kind kind = Kind::kFixed;
  double mean = 0.0;  ///< kNormal: mean.
  double sd = 0.0;    ///< kNormal: standard deviation, >= 0.
  double lo = 0.0;    ///< kNormal: min (clamp); kUniform: lower end.
  double hi = 0.0;    ///< kNormal: max (clamp); kUniform: upper end; >= lo.

  /// Whether the number is drawn.
  bool drawn() const { return kind != Kind::kFixed; }
  /// Field-by-field equality.
  bool operator==(const Spread&) const = default;
};

/// A person: a vertical cylinder that walks its path, scripted (default) or reactive.
/// After the last leg the person stands.
struct HumanSpec {
  Vec2 start{0.0, 0.0};   ///< start: [x, y], m.
  double radius_m = 0.2;  ///< radius_m: > 0.
  std::vector<Leg> path;  ///< path: legs in order; may be empty (standing person).
  HumanModelKind model = HumanModelKind::kScripted;  ///< model: scripted | social-force | orca.
  /// desired_speed_mps: walking speed of a reactive person, m/s (a leg's speed_mps wins
  /// for that leg); the top speed too. Default 1.2 (social-force), 1.0 (orca, CrowdNav).
  double desired_speed_mps = 1.2;
  RobotAs robot_as = RobotAs::kAgent;      ///< robot_as: agent | obstacle | ignored.
  Behavior behavior = Behavior::kRegular;  ///< behavior: social-force only.
  /// behavior_dist_m: the behaviour's distance, edge to edge, m; 0: its default
  /// (surprised 4, curious 1.5, scared 3, threatening 1.4).
  double behavior_dist_m = 0.0;
  double behavior_duration_s = 40.0;  ///< behavior_duration_s: how long it lasts once seen, s.
  bool behavior_once = false;         ///< behavior_once: at most one time per run.
  /// How desired_speed_mps, behavior_dist_m and behavior_duration_s are drawn per run
  /// (kFixed: as written above; when drawn, the number above is the spread's centre).
  Spread desired_speed_spread, behavior_dist_spread, behavior_duration_spread;

  /// Field-by-field equality.
  bool operator==(const HumanSpec&) const = default;
};

/// A scripted path turned into timed straight segments, for lookup by time.
class HumanTrack {
 public:
  explicit HumanTrack(const HumanSpec& spec);
  /// Position at time t_s >= 0. `hint` caches the segment index for monotonic queries.
  Vec2 position_at(double t_s, size_t* hint) const;
  /// Body radius, m.
  double radius_m() const { return radius_m_; }
  /// The person as specified (model, speeds, behaviour).
  const HumanSpec& spec() const { return spec_; }
  /// Fastest this person walks, m/s: the largest leg speed, or the desired speed.
  double max_speed_mps() const { return max_speed_mps_; }

  /// The straight piece of a scripted path that position_at(t_s) lies on.
  struct Piece {
    double t1_s;        ///< When the piece ends (path time, s); +inf at rest after the path.
    Vec2 velocity_mps;  ///< Velocity along it, m/s: zero in a wait and at rest.
  };
  /// The piece at path time t_s >= 0 (where position_at is linear in t_s). `hint` as in
  /// position_at. The adaptive world step (bench/core world_driver) never steps across
  /// t1_s in one go, so a person's chord is always its path.
  Piece piece_at(double t_s, size_t* hint) const;

 private:
  struct Segment {
    double t0_s, t1_s;
    Vec2 p0, p1;
  };
  std::vector<Segment> segments_;
  Vec2 rest_;
  double radius_m_;
  HumanSpec spec_;
  double max_speed_mps_ = 0.0;
};

/// The behaviour's distance for `spec`: behavior_dist_m, or the behaviour's default, m.
double behavior_dist_m(const HumanSpec& spec);

/// The distance of `behavior` when behavior_dist_m is 0 (surprised 4, curious 1.5, scared
/// 3, threatening 1.4; 0 for the others), m.
double default_behavior_dist_m(Behavior behavior);

/// Scared people feel the robot's social force this many times stronger (HuNavSim).
inline constexpr double kScaredFactor = 20.0;

/// Everything fixed during a run.
struct WorldModel {
  PlatformSpec platform;
  SonarSpec sonar;
  std::vector<HumanTrack> humans;
  std::vector<Box> obstacles;
  Vec2 robot_start{0.0, 0.0};
  double robot_heading_rad = 0.0;
  /// Largest physics step, s. 1 ms keeps a 2 m/s closing speed to 2 mm per step.
  double max_step_s = 0.001;
  /// How often reactive people choose a new velocity, s: the scenario's 1 / people_rate_hz.
  /// Between decisions they walk straight; 0.05 s (20 Hz) is finer than CrowdNav's 0.25 s.
  double people_period_s = 0.05;
};

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_WORLD_MODEL_H_
