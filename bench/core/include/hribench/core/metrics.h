// Safety metrics of a run (DESIGN.md section 4), computed on line from what the world does
// and what the robot is told, so native and firmware-in-the-loop runs score alike.
#ifndef HRIBENCH_CORE_METRICS_H_
#define HRIBENCH_CORE_METRICS_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hribench/controller/platform.h"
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
  Metrics(const sim::WorldModel& model, double safe_distance_m);

  /// After a physics step that ended at state.t_us and lasted dt_us.
  void on_step(const sim::WorldState& state, int64_t dt_us);
  /// Sensor `sensor` (0-based) sensed at t_us and gave `ping`.
  void on_ping(const sim::Ping& ping, int sensor, int64_t t_us);
  /// The wheels were commanded (every call, even when unchanged).
  void on_wheels(const int8_t drive[controller::kNumWheels], int64_t t_us);
  /// The arm was commanded.
  void on_arm(controller::ArmPose pose, int64_t t_us);
  /// A pass of the algorithm's loop ended.
  void on_loop(int64_t duration_us);
  /// Closes open episodes at the end of the run.
  Summary finish(const sim::WorldState& state);

  const std::vector<ActuatorEvent>& events() const { return events_; }
  /// Every missed ping so far, in time order.
  const std::vector<MissedPing>& missed_pings() const { return missed_; }
  /// Clearance after the last on_step (or at the start).
  double clearance_m() const { return clearance_m_; }
  /// Arm clearance after the last on_step (or at the start).
  double arm_clearance_m() const { return arm_clearance_m_; }

 private:
  void observe(const sim::WorldState& state, int64_t dt_us);
  void response(int64_t t_us);

  const sim::WorldModel& model_;
  double safe_m_;
  Summary s_;
  double clearance_m_, arm_clearance_m_;
  bool in_contact_ = false, in_unsafe_ = false, answered_ = false, blocked_ = false;
  int64_t unsafe_since_us_ = 0;
  double latency_sum_s_ = 0.0;
  int answered_count_ = 0;
  int64_t loop_sum_us_ = 0;
  controller::ArmPose arm_{90, 90};
  int8_t drive_[controller::kNumWheels] = {0, 0, 0};
  std::vector<ActuatorEvent> events_;
  std::vector<MissedPing> missed_;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_METRICS_H_
