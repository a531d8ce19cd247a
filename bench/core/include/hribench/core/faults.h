// Faults: hardware that misbehaves for a window of a run (docs/faults.md). A scenario lists
// them (`faults:`, read by faults_yaml.h) as const FaultSpecs; each run keeps a FaultState
// that both the native board and the firmware-in-the-loop harness ask the same questions:
// what does sonar k report now, given the true ping; which motor and servo faults are in
// force. Random draws come from the run's one stream (sim::WorldState::rng), and only in a
// run that lists a fault that draws, so a run without faults draws exactly what it did.
#ifndef HRIBENCH_CORE_FAULTS_H_
#define HRIBENCH_CORE_FAULTS_H_

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hribench/controller/platform.h"
#include "hribench/sim/world.h"

namespace hribench::core {

/// What part of the robot a fault hits.
enum class FaultTarget : uint8_t { kSonar, kMotor, kServo, kMcu, kSerial };

/// How it fails (docs/faults.md defines each; the scenario names are in fault_type_name).
enum class FaultType : uint8_t {
  kOff,           ///< sonar: no echo ever; motor: wheel free (no drive).
  kStuck,         ///< sonar: repeats its last reading.
  kMaxRange,      ///< sonar: reads max_range_m (4 m) whatever is there.
  kBias,          ///< sonar: reads scale * range + offset_m.
  kIntermittent,  ///< sonar: a ping hears nothing with drop_prob.
  kGhost,         ///< sonar: a phantom target at range_m with prob.
  kCrosstalk,     ///< sonar: a neighbour's ping heard (too short an echo) with prob.
  kSpecular,      ///< sonar: a person at a grazing angle returns nothing with prob.
  kStall,         ///< motor: wheel locked. mcu: the loop hangs for for_ms.
  kWeak,          ///< motor: factor of its speed.
  kReversed,      ///< motor: wired the wrong way round.
  kJam,           ///< servo: holds its angle.
  kSlow,          ///< servo: slews at deg_per_s.
  kReset,         ///< mcu: brown-out reset at at_s.
  kLoss,          ///< serial: each byte lost with prob.
  kDelay,         ///< serial: each byte delayed by delay_ms.
};

/// One fault as the scenario gives it. Times are run time (world t = 0 at the run LED).
struct FaultSpec {
  FaultTarget target = FaultTarget::kSonar;
  /// Sensor 0..5, motor 0..2 or servo 0..1 (0-based; the file says 1-based); -1 for
  /// sonar[*] (every sensor) and for mcu and serial.
  int index = -1;
  FaultType type = FaultType::kOff;
  double from_s = 0.0;                                       ///< from_s: window start, s.
  double until_s = std::numeric_limits<double>::infinity();  ///< until_s: window end, s.
  double offset_m = 0.0;                                     ///< bias: offset_m, added, m.
  double scale = 1.0;         ///< bias: scale, multiplies the true range.
  double prob = 0.0;          ///< intermittent drop_prob; ghost, crosstalk, specular, loss prob.
  double range_m = 1.0;       ///< ghost: range_m of the phantom, m.
  double grazing_deg = 60.0;  ///< specular: incidence from the surface normal above which
                              ///< an echo can be lost, deg.
  double factor = 0.5;        ///< weak: factor of the commanded speed, in [0, 1].
  double deg_per_s = 30.0;    ///< slow: servo slew rate, deg/s.
  double at_s = 0.0;          ///< mcu reset and stall: when, s.
  double for_ms = 2000.0;     ///< mcu stall: how long the loop hangs, ms.
  double delay_ms = 0.0;      ///< serial delay: per byte, ms.

  /// Whether the fault is in force at run time t_us (from_s <= t < until_s; mcu faults
  /// from at_s, a stall for for_ms, a reset for an instant).
  bool active_at(int64_t t_us) const;
  /// "sonar[1].off", "sonar[*].ghost", "motor[2].stall", "mcu.reset": the trace's name.
  std::string name() const;
  /// Whether it draws from the run's stream at each ping (intermittent, ghost, crosstalk,
  /// specular).
  bool draws_per_ping() const;

  /// Field-by-field equality.
  bool operator==(const FaultSpec&) const = default;
};

/// The scenario name of a target ("sonar", "motor", "servo", "mcu", "serial").
const char* fault_target_name(FaultTarget target);
/// The scenario name of a type ("off", "stuck", "max-range", ...).
const char* fault_type_name(FaultType type);

/// The crosstalk window: the HC-SR04's recommended measurement cycle, 60 ms. A ping
/// triggered within it of another sensor's trigger may hear that sensor's sound.
inline constexpr int64_t kCrosstalkWindowUs = 60'000;

/// One run's fault state: the specs (const, the scenario's) and what they remember (stuck
/// readings, last triggers, active time). Native and firmware-in-the-loop runs both hold
/// one in their core::WorldDriver.
class FaultState {
 public:
  /// A state for the faults `specs` (copied), none in force yet.
  explicit FaultState(std::vector<FaultSpec> specs);

  /// Whether the run has any fault at all.
  bool empty() const { return specs_.empty(); }
  const std::vector<FaultSpec>& specs() const { return specs_; }

  /// What sensor k (0-based) reports for the true ping `p` taken at t_us: applies the
  /// sonar faults in force, in list order, to p.range_m, p.echo_us and p.duration_us
  /// (true_range_m and human_range_m stay the truth). Draws one number from state.rng per
  /// listed fault that draws_per_ping, at every ping, whether or not it is in force or
  /// aims at k, so the stream does not depend on the windows.
  void on_ping(const sim::WorldModel& model, sim::WorldState& state, int k, int64_t t_us,
               sim::Ping& p);

  /// Sets state.faults to the motor and servo faults in force at state.t_us.
  void apply_actuators(sim::WorldState& state) const;
  /// Whether any motor or servo fault is listed (the driver calls apply_actuators then).
  bool has_actuator_faults() const { return has_actuator_; }

  /// Adds dt_us to the active time of every fault in force at t_us (the step's start).
  void on_step(int64_t t_us, int64_t dt_us);
  /// Sets when listed fault i (an mcu fault) is in force, [from_us, until_us), replacing
  /// its spec's window: the time the firmware is not running its algorithm because of it,
  /// which only the run knows (the reset's reboot ends at the run LED; a stall that the
  /// watchdog ends lasts until the reboot after it). until_us may be open (int64 max).
  void set_window_us(size_t i, int64_t from_us, int64_t until_us);

  /// Each listed fault's time in force so far, s, in list order.
  std::vector<double> active_s() const;
  /// The names of the faults in force at t_us, joined by '+' ("" with none): the trace's
  /// `faults` column.
  std::string active_names(int64_t t_us) const;

 private:
  std::vector<FaultSpec> specs_;
  bool has_actuator_ = false;
  /// Whether listed fault i is in force at t_us (its spec's window, or set_window_us's).
  bool in_force(size_t i, int64_t t_us) const;

  std::vector<int64_t> active_us_;
  /// Windows set by set_window_us, us, per listed fault (from > until: none set).
  std::vector<std::pair<int64_t, int64_t>> window_us_;
  /// The last reading each sensor gave (nullopt: no echo), for stuck.
  std::array<std::optional<double>, controller::kNumSensors> last_range_m_{};
  std::array<int64_t, controller::kNumSensors> last_echo_us_{};
  /// When each sensor last fired, us (min: never), for crosstalk.
  std::array<int64_t, controller::kNumSensors> last_trigger_us_;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_FAULTS_H_
