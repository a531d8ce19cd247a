// People in the world: how each one chooses where to go (a HumanModel per person: scripted,
// social-force or orca, see docs/people.md) and how their bodies move without passing
// through the robot, each other, walls or boxes.
#ifndef HRIBENCH_SIM_PEOPLE_H_
#define HRIBENCH_SIM_PEOPLE_H_

#include <cstdint>
#include <random>
#include <span>

#include "hribench/sim/geometry.h"
#include "hribench/sim/world_model.h"

namespace hribench::sim {

struct WorldState;

/// How deep one body may press into another, m. A step that would go deeper is cut at
/// this depth, so a contact is a clearance in [-1 mm, 0] and is still seen (and timed) as
/// a contact; the bound is 1 cm.
inline constexpr double kContactDepth_m = 0.001;

/// Everything of one person that changes during a run, besides the position (which is
/// WorldState::humans[i], for the sonar, the metrics and the trace).
struct PersonState {
  Vec2 velocity_mps{0.0, 0.0};  ///< Velocity over the last step, m/s.
  Vec2 command_mps{0.0, 0.0};   ///< Reactive models: the velocity the model chose last.
  /// Facing: the walking direction, held when standing; followed at each decision only for
  /// the behaviours that read it (all but regular and impassive), rad.
  double heading_rad = 0.0;
  size_t goal = 0;                 ///< Index of the current leg in HumanSpec::path.
  int64_t path_us = 0;             ///< Scripted: time along the path; reactive: time in a wait.
  double free_m = 0.0;             ///< Distance it may still move before contacts are checked.
  int64_t behavior_since_us = -1;  ///< When the behaviour became active; -1: not active.
  bool behavior_spent = false;     ///< A `once` behaviour has run.
  /// This run's values of the person's drawn numbers (HumanSpec::*_spread), set by
  /// init_people: the spec's numbers, or draws from the run's stream.
  double desired_speed_mps = 0.0;
  double behavior_dist_m = 0.0;      ///< Resolved: never 0 for a behaviour with a distance.
  double behavior_duration_s = 0.0;  ///< s.
  /// Reactive models: where and when the current straight piece began (the last decision,
  /// or the last contact that cut a step short). The position on the piece is
  /// piece_from_m + command_mps * (t - piece_from_us), a function of the time alone, so
  /// one long step and many short ones to the same instant put the person at the same
  /// point to the bit (the adaptive world step relies on it).
  Vec2 piece_from_m{0.0, 0.0};
  int64_t piece_from_us = 0;  ///< us.
};

/// One body as a person perceives it.
struct Body {
  Vec2 position_m{0.0, 0.0};
  Vec2 velocity_mps{0.0, 0.0};
  double radius_m = 0.0;
};

/// What a person perceives at a decision: the robot, the other people and the obstacles.
struct Surroundings {
  Body robot;                      ///< The robot's disc and velocity.
  double robot_heading_rad = 0.0;  ///< Where the robot faces, rad.
  std::span<const Body> people;    ///< Every person, this one included (skip `self`).
  size_t self = 0;                 ///< This person's index in `people`.
  std::span<const Box> obstacles;  ///< Walls and boxes.
  int64_t t_us = 0;                ///< Now.
  /// Optional: the social force on person i from person j (people[i], people[j] as
  /// social_force_between takes them) at [i * people.size() + j], m/s^2, for the rows of the
  /// social-force people; empty when the model is to compute them itself.
  std::span<const Vec2> social_forces;
};

/// A person's mind: from its own state, its goal and its surroundings, the velocity it
/// walks at until the next decision. Implementations hold no state (the state is
/// PersonState), so one instance serves every person and every run.
class HumanModel {
 public:
  virtual ~HumanModel() = default;
  /// The velocity to walk at for the next dt_s, m/s. May update the goal, wait and
  /// behaviour fields of `state` (reaching a goal, starting a behaviour).
  virtual Vec2 next_velocity(const HumanSpec& spec, PersonState& state, const Surroundings& around,
                             double dt_s) const = 0;
};

/// The model of each reactive kind (social-force, orca); nullptr for scripted, whose
/// position is its path at its own clock (HumanTrack), not a velocity.
const HumanModel* human_model(HumanModelKind kind);

/// Sets up the people of a fresh state (positions at t = 0, PersonState). Draws each
/// person's drawn numbers from state.rng in a fixed order: person by person, and for each
/// desired speed, behaviour distance, behaviour duration (a normal draw takes two numbers
/// of the stream, a uniform one); fixed numbers draw nothing.
void init_people(const WorldModel& model, WorldState& state);

/// One value of `spread` from `rng` (kFixed: `fixed`, drawing nothing).
double draw_number(const Spread& spread, double fixed, std::mt19937_64& rng);

/// Moves every person by dt_us, after the robot has moved; state.t_us is already the new
/// time. Reactive people decide a new velocity every model.people_period_s.
void step_people(const WorldModel& model, WorldState& state, int64_t dt_us);

/// Whether moving the robot from state.position to `next` would press it into a person
/// deeper than kContactDepth_m (a robot may always move away from a person).
bool robot_presses_person(const WorldModel& model, const WorldState& state, const Vec2& next);

/// The largest fraction f in [0, 1] of the move from p0 to p1 of a disc of radius r that
/// keeps it no deeper than kContactDepth_m in the disc at c of radius rc. A disc already
/// deeper may move only where that does not take it deeper (f = 1 or 0).
double allowed_fraction_disc(const Vec2& p0, const Vec2& p1, double r, const Vec2& c, double rc);

/// The same for a box.
double allowed_fraction_box(const Vec2& p0, const Vec2& p1, double r, const Box& box);

/// How long a disc of radius r at p0, walking at v_mps on a piece that starts at p0, stays
/// exactly at p0 against a disc at c of radius rc that stays put, s; 0 when it does not.
/// Held means at (to the bit) or deeper than kContactDepth_m in the other disc and walking
/// deeper: then allowed_fraction_disc gives exactly 0 for every move p0 -> p0 + v_mps dt with dt
/// from 1 us to the time returned, so step_people leaves the disc at p0 to the bit however
/// the time is cut into steps (the adaptive world step relies on it). The time returned is
/// half the time after which the walk would leave the other disc's contact limit again,
/// which keeps each step's decrease of the squared distance far above its rounding; 0 when
/// the walk goes inward slower than 1e-4 m/s.
double held_against_disc_s(const Vec2& p0, const Vec2& v_mps, double r, const Vec2& c, double rc);

/// The social force on a person at pi moving at vi from an agent at pj moving at vj, per
/// unit mass, m/s^2 (docs/people.md, the interaction term; exposed for its hand-worked test).
Vec2 social_force_between(const Vec2& pi, const Vec2& vi, const Vec2& pj, const Vec2& vj);

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_PEOPLE_H_
