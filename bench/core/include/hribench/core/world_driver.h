// The world driver: advances the simulated world in lockstep with a board's calls and feeds
// the metrics and the trace. The native board (native_board.h) and firmware-in-the-loop
// (fil/) both drive the world through one, so they are scored and logged the same way.
#ifndef HRIBENCH_CORE_WORLD_DRIVER_H_
#define HRIBENCH_CORE_WORLD_DRIVER_H_

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hribench/core/faults.h"
#include "hribench/core/metrics.h"
#include "hribench/core/scenario.h"
#include "hribench/core/trace.h"
#include "hribench/sim/world.h"

namespace hribench::core {

/// What a run produced.
struct RunOutput {
  std::string scenario;   ///< Scenario name.
  std::string algorithm;  ///< Algorithm name.
  uint64_t seed = 1;
  double safe_distance_m = 0.5;
  /// The algorithm's parameters as the run used them (the scenario's robot.params with
  /// --param applied, defaults filled in), by name in the order of its table, each in the
  /// unit its name ends with.
  std::vector<std::pair<std::string, int32_t>> params;
  Summary summary;
  std::vector<TraceRow> trace;  ///< One row per log period; empty when not traced.
  size_t num_humans = 0;        ///< People in the scenario: trace.csv's h columns.
  std::vector<ActuatorEvent> events;
  std::vector<MissedPing> missed_pings;  ///< Pings that missed a person inside the safe distance.
  std::vector<FaultSpec> faults;         ///< The scenario's faults, as given.
  std::vector<double> fault_active_s;    ///< Each fault's time in force, s (faults' order).
  /// What ran the controller: "native" (the host build, run_native) or "fil" (the firmware
  /// ELF on simavr). summary.json carries it, so a result says how it was made.
  std::string runner = "native";
};

/// Advances a world model in lockstep with a board, feeding the metrics and the trace.
/// The native board and firmware-in-the-loop both drive the world through one of these,
/// so they are scored and logged the same way.
class WorldDriver {
 public:
  /// `model` must outlive the driver. With `trace` off no trace rows are kept. The world
  /// is stepped as scenario.step_mode says.
  WorldDriver(const Scenario& scenario, const sim::WorldModel& model, bool trace);

  /// Advances to t_us (clamped to the end of the run). Physics steps end on the global
  /// max_step grid or at t_us, so where a ping or a wait ends never changes the steps in
  /// between, and the trace rows (multiples of the log period) always fall on a step
  /// boundary. In StepMode::kAdaptive a step may skip grid points while the world is quiet
  /// (quiet_end_us); every step end is still one of the reference's. An untraced adaptive
  /// run also defers a quiet advance: the world is brought to the clock (one long step)
  /// only when something reads or changes it (sync).
  void advance_to(int64_t t_us);

  /// Advances by dt_us.
  void advance(int64_t dt_us) { advance_to(now_us() + dt_us); }

  /// The run's clock, µs: where the last advance_to went (the world may lag behind it
  /// while it is quiet; state() brings it there).
  int64_t now_us() const { return clock_us_; }
  int64_t end_us() const { return end_us_; }
  bool finished() const { return clock_us_ >= end_us_; }

  const sim::WorldModel& model() const { return model_; }
  /// The world at now_us().
  sim::WorldState& state() {
    sync();
    return state_;
  }
  /// The metrics, up to date at now_us() (a caller may change them, e.g. on_loop).
  Metrics& metrics() {
    sync();
    return metrics_;
  }
  /// The run's fault state (the scenario's faults; empty for a healthy robot).
  FaultState& faults() {
    sync();
    return faults_;
  }

  /// Sensor k (0-based) pings now: the world is sensed (sim::ping), the sonar faults in
  /// force decide what the module reports, and the metrics are told. Native and FIL runs
  /// both ping through here.
  sim::Ping ping(int k);

  /// Sets the latest reading of sensor k (nullopt: no echo) as of now_us(), as logged in
  /// trace.csv from the next row after now on.
  void set_reading(int k, std::optional<double> range_m);

  /// Commands the wheels and tells the metrics.
  void command_wheels(const int8_t drive[controller::kNumWheels]);
  /// Commands the arm servos and tells the metrics.
  void command_arm(controller::ArmPose pose);
  /// A pass of the algorithm's loop that took duration_us ended now: tells the metrics
  /// (Metrics::on_loop), as metrics().on_loop(duration_us) does, keeping the quiet horizon
  /// when the pass moves no threshold (keep_quiet_until).
  void on_loop(int64_t duration_us);

  /// Ends the run and collects its outputs.
  RunOutput finish(const Scenario& scenario);

 private:
  /// Writes the trace row due at the world's time (traced runs) and moves the next
  /// row's instant past it.
  void log_row();
  /// Writes the rows due strictly inside the quiet step that just ended, which began in
  /// `from`: each from a step of the same kind from `from` to the row's instant.
  void log_rows_within(const sim::WorldState& from);
  /// The base centre a long step of the kind being taken from `from` reaches at t_us,
  /// moving the robot only (the step's robot half; the people stay), m. log_rows_within's
  /// velocity for a row's margin.
  sim::Vec2 robot_stepped_to(const sim::WorldState& from, int64_t t_us) const;
  /// Takes into readings_ the readings set before `row_us` that a deferred world held back.
  void apply_readings_before(int64_t row_us);
  /// Steps the world from its own time to t_us (the stepping advance_to describes). With
  /// `open_known` the first step takes its quiet end from the open end quiet_until_us found
  /// for this very state (open_end_us_), as quiet_end_us(t_us) would give it.
  void step_to(int64_t t_us, bool open_known = false);
  /// Brings a deferred world to the clock: one quiet step to clock_us_.
  void sync() {
    if (state_.t_us < clock_us_) step_to(clock_us_);
    quiet_until_us_ = -1;
    open_t_us_ = -1;
  }
  /// The latest time a deferred advance may reach from the world's own time: the quiet
  /// horizon (quiet_end_us to the end of the run), computed once per world time, or a kept
  /// bound no later than it (keep_quiet_until; quiet_kept_ says which).
  int64_t quiet_until_us();
  /// quiet_until_us_ when a board call that syncs may keep it (keep_quiet_until): the robot
  /// at rest (no wheel driven or turning, no servo slewing) and the horizon known and
  /// keepable (quiet_keepable_); -1 otherwise. Read before the call's sync.
  int64_t keepable_quiet_until_us() const;
  /// After the sync of a board call that changed nothing the quiet horizon reads (a ping, a
  /// command equal to the one in force, a loop pass that leaves T_r as it was): takes
  /// kept_us, keepable_quiet_until_us() before the sync, as a bound on the horizon of the
  /// world's new time (why it is no later than that horizon is beside the code).
  void keep_quiet_until(int64_t kept_us);
  /// The latest time up to stop_us (a grid point, or stop_us itself) that one step may
  /// reach with nothing able to change an outcome on the way: the robot at rest or moving
  /// as robot_motion allows (its speed added to the people's closing speeds), no faults, each
  /// person on one straight piece (of its path, or a reactive person's between two decisions) and
  /// clear of every metric's threshold, of each other and of the boxes by twice what it can walk. 0
  /// when the world is not quiet. A caller that takes only an end past `need_us` (step_to: past
  /// the grid step it would take otherwise) may get 0 for one at or before it, so the checks
  /// can stop at the first budget that rules it out; need_us <= the world's time asks for the
  /// end itself. It is stopped_end_us(open_quiet_end_us(...), stop_us).
  int64_t quiet_end_us(int64_t stop_us, int64_t need_us = 0) {
    return stopped_end_us(open_quiet_end_us(stop_us, need_us), stop_us);
  }
  /// quiet_end_us before its stop's own terms: the latest instant the robot and the people
  /// allow with every budget but the stop's applied, and capped at stop_us; 0 when not quiet.
  /// For a stop no later than stop_us, stopped_end_us of this value is what a call with that
  /// stop gives (why is beside people_open_end_us), so one value of the world's time serves
  /// every later stop at that time.
  int64_t open_quiet_end_us(int64_t stop_us, int64_t need_us);
  /// An open end (open_quiet_end_us) stopped at stop_us: cut to the stop's own budget,
  /// (stop_us - t) s in whole microseconds floored as the people's budgets are, then stop_us
  /// itself when it reaches it, else the grid point at or below it. 0 stays 0.
  int64_t stopped_end_us(int64_t open_us, int64_t stop_us) const;
  /// The straight piece person h walks from now: its velocity and the last instant it
  /// holds (us; now when it ends now, INT64_MAX when it never ends). A scripted person's
  /// is the piece of its path; a reactive person's runs to the next decision.
  struct PersonPiece {
    sim::Vec2 velocity_mps;
    int64_t end_us;
  };
  PersonPiece person_piece(size_t h) const;
  /// What bounds a long step's robot side (robot_motion): whether one may be taken at all,
  /// the most any point of the base can move per second over it (the arm is still: a
  /// translating base carries its tip along), and the longest step that keeps the base's
  /// path within a tenth of a millimetre of a straight line walked at constant speed (the
  /// chords observe_quiet_step measures).
  struct RobotMotion {
    bool allowed = true;     ///< false: the robot moves in a way a long step cannot follow.
    double speed_mps = 0.0;  ///< Bound on the base centre's speed over the step, m/s.
    int64_t max_us = std::numeric_limits<int64_t>::max();  ///< Longest step, us.
  };
  /// The robot side of quiet_end_us: the robot at rest gives speeds of 0 and no step limit;
  /// a base that translates (wheels at or lagging toward targets that cannot turn it)
  /// gives the bounds above; a base that may turn, steps of at most 10 ms taken in the
  /// reference's robot steps (reference_steps_motion); a servo slewing while the base stands,
  /// no limit (slewing_arm_motion). Refused while a servo slews and the base moves. Among
  /// reactive people a lagging wheel's steps, too, are taken in the reference's robot steps
  /// (robot_in_reference_steps): a decision is taken by a 1 ms grid step of its own
  /// (person_piece), so a person steers by the robot's velocity over that step in both step
  /// modes, and by its pose, which is then the reference's to the bit.
  RobotMotion robot_motion() const;
  /// The people's part of open_quiet_end_us, with the robot moving as `robot` bounds it: the
  /// latest such time as the people (and the robot's step limit and its own clearances)
  /// allow, capped at stop_us, 0 when they do not (or, for need_us past the world's time,
  /// when it would be at or before need_us).
  int64_t people_open_end_us(int64_t stop_us, const RobotMotion& robot, int64_t need_us);
  /// people_open_end_us's people held at a contact: each reactive person who presses into
  /// a body that stays put over the step (the robot at rest, a standing person, or another
  /// held person) and so stands exactly where it is (sim::held_against_disc_s) gets a piece
  /// speed of 0 in piece_speed_mps_; returns end_us cut to the time every hold lasts.
  int64_t held_people_end_us(int64_t end_us, const RobotMotion& robot);
  /// `budget_s` cut to what the robot's own clearances allow: nine tenths of the base's way
  /// to the nearest box at robot.speed_mps (kBudgetShare in world_driver.cpp; 0 when it
  /// touches one).
  double robot_budget_s(const RobotMotion& robot, double budget_s) const;
  /// After a quiet step from the positions in quiet_from_ and the base's pose in robot_from_
  /// and heading_from_: the step's own least clearances, from the chords of the people
  /// relative to the base and to the tip.
  void observe_quiet_step(int64_t dt_us);
  /// Whether every wheel is undriven and at rest.
  bool wheels_still() const;
  /// The wheels' sums robot_motion and in_reference_steps read, m/s: of each wheel's larger
  /// magnitude of its speed now and its target, of the speeds now and of the targets; and
  /// whether a wheel lags (its speed is not its target).
  struct WheelSums {
    double wheels_mps = 0.0, now_mps = 0.0, target_mps = 0.0;
    bool lagging = false;
  };
  WheelSums wheel_sums() const;
  /// Whether wheels with sums `w` move the robot in the reference's own steps: while the
  /// base may turn (the speeds or their targets sum to non-zero), and among reactive people
  /// while a wheel lags.
  bool in_reference_steps(const WheelSums& w) const;
  /// robot_motion's answer while the base may turn, or a wheel lags among reactive people
  /// (wheels_mps: the wheels' summed largest speeds over the step, m/s): a long step of at
  /// most 10 ms at the base's speed bound, taken in the reference's own robot steps
  /// (step_as_reference); none while a person touches the base.
  RobotMotion reference_steps_motion(double wheels_mps) const;
  /// Steps s by dt_us as the reference's steps move the robot (sim::step_robot once per
  /// reference step: its pose, wheels and servos end the reference's to the bit) and the
  /// people once (their scripted positions depend on the path time alone). Returns what
  /// the metrics take from those steps (Metrics::ReferenceSteps).
  Metrics::ReferenceSteps step_as_reference(sim::WorldState& s, int64_t dt_us) const;
  /// Whether a long step from now moves the robot in the reference's own steps
  /// (step_as_reference) and so defers no advance: in_reference_steps of the wheels now.
  bool robot_in_reference_steps() const;
  /// Whether a servo has not reached its command (sim::step slews it).
  bool servos_slew() const;
  /// robot_motion's answer while a servo slews: a long step only with the wheels still (the
  /// base stands); it must then slew the servos as the reference does (slew_as_reference)
  /// and sample the arm clearance at the reference's step ends (slewing_arm_clearance_m).
  RobotMotion slewing_arm_motion(bool wheels_still) const;
  /// Sets s's servo angles to those the reference's steps reach at s.t_us from
  /// servo1_deg and servo2_deg at from_us: one sim::slew_servos per reference step (a
  /// step ends at every grid point and log instant; no board call falls inside a long
  /// step, as a slewing servo defers no advance).
  void slew_as_reference(int64_t from_us, double servo1_deg, double servo2_deg,
                         sim::WorldState& s) const;
  /// After a long step from slew_from_ over which a servo slewed (the base standing): the
  /// least arm clearance at the reference's step ends strictly inside it, +inf when there
  /// are none, m.
  double slewing_arm_clearance_m() const;
  /// Whether slewing_arm_clearance_m could be below the run's least arm clearance so far:
  /// false when every person's chord over the step keeps out of the arm's reach of the
  /// standing base by more than that minimum, so the samples would change nothing.
  bool slewing_arm_may_matter() const;

  const sim::WorldModel& model_;
  sim::WorldState state_;
  Metrics metrics_;
  FaultState faults_;
  bool trace_;
  std::vector<TraceRow> rows_;
  sim::WorldState step_from_;  ///< A traced long step's start (log_rows_within's input).
  /// robot_stepped_to's scratch state (kept to reuse its vectors' storage).
  mutable sim::WorldState robot_scratch_;
  std::array<std::optional<double>, controller::kNumSensors> readings_{};
  /// A reading set while the world was deferred behind the clock: the rows the world
  /// writes on its way to t_us must not show it yet.
  struct PendingReading {
    int64_t t_us;
    int sensor;
    std::optional<double> range_m;
  };
  std::vector<PendingReading> pending_readings_;  ///< In time order.
  int64_t end_us_, step_us_, log_us_, next_log_us_;
  bool adaptive_;                      ///< StepMode::kAdaptive and no faults.
  std::vector<sim::Vec2> quiet_from_;  ///< People's positions at the start of a quiet step.
  sim::Vec2 robot_from_{0.0, 0.0};     ///< The base centre at the start of a quiet step.
  double heading_from_ = 0.0;          ///< The base's heading then, rad.
  /// The start of a quiet step over which a servo slews: its time and servo angles, deg.
  struct SlewFrom {
    int64_t t_us = 0;
    double servo1_deg = 0.0, servo2_deg = 0.0;
  };
  SlewFrom slew_from_;
  /// Whether any person is reactive (not scripted): fixed by the model.
  bool reactive_people_;
  bool slewing_step_ = false;  ///< The quiet step being taken slews a servo.
  /// The quiet step being taken moves the robot in the reference's own steps
  /// (robot_in_reference_steps).
  bool reference_robot_steps_ = false;
  int64_t clock_us_ = 0;         ///< now_us(); the world's own time is state_.t_us.
  int64_t quiet_until_us_ = -1;  ///< quiet_until_us() of the world's time; -1: unknown.
  /// quiet_until_us_ is a kept bound (keep_quiet_until), not the world's own horizon.
  bool quiet_kept_ = false;
  /// The last people_open_end_us's every budget came from a closing speed of 0 or at least
  /// kKeepClosingMps (world_driver.cpp), as keep_quiet_until needs.
  bool quiet_keepable_ = false;
  /// The open end (open_quiet_end_us) quiet_until_us found at the world's time open_t_us_,
  /// with the run's end as its stop; open_t_us_ is -1 when there is none (every sync, and
  /// so every board call that can change the world, forgets it). advance_to's step_to takes
  /// its first step from it instead of asking the same state again.
  int64_t open_t_us_ = -1, open_end_us_ = 0;

  /// people_open_end_us's scratch: each person's piece speed, m/s.
  std::vector<double> piece_speed_mps_;
  /// held_people_end_us's scratch: whether each person is held, and for how long, s.
  std::vector<char> held_;
  std::vector<double> hold_s_;
  /// people_open_end_us's memo of each person's nearest box: a point where the person
  /// stood and that point's distance to the nearest box, m (0: none yet). Boxes stand, so
  /// a person within d of the point is at least the distance less d from every box.
  std::vector<sim::Vec2> box_anchor_m_;
  std::vector<double> box_anchor_dist_m_;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_WORLD_DRIVER_H_
