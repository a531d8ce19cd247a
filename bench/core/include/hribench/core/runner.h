// Running a scenario: the world driven in lockstep with the controller's board calls.
#ifndef HRIBENCH_CORE_RUNNER_H_
#define HRIBENCH_CORE_RUNNER_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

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
  Summary summary;
  std::string trace_csv;  ///< Empty when the run was not traced.
  std::vector<ActuatorEvent> events;
  /// What ran the controller: "native" (the host build, run_native) or "fil" (the firmware
  /// ELF on simavr). summary.json carries it, so a result says how it was made.
  std::string runner = "native";
};

/// Advances a world model in lockstep with a board, feeding the metrics and the trace.
/// The native board and firmware-in-the-loop both drive the world through one of these,
/// so they are scored and logged the same way.
class WorldDriver {
 public:
  /// `model` must outlive the driver. With `trace` off no trace text is built.
  WorldDriver(const Scenario& scenario, const sim::WorldModel& model, bool trace);

  /// Advances to t_us (clamped to the end of the run). Physics steps lie on the global
  /// max_step grid, so where a ping or a wait ends never changes the steps in between,
  /// and the trace rows (multiples of the log period) always fall on a step boundary.
  void advance_to(int64_t t_us);

  /// Advances by dt_us.
  void advance(int64_t dt_us) { advance_to(state_.t_us + dt_us); }

  int64_t now_us() const { return state_.t_us; }
  int64_t end_us() const { return end_us_; }
  bool finished() const { return state_.t_us >= end_us_; }

  const sim::WorldModel& model() const { return model_; }
  sim::WorldState& state() { return state_; }
  Metrics& metrics() { return metrics_; }

  /// Sets the latest reading of sensor k (nullopt: no echo), as logged in trace.csv.
  void set_reading(int k, std::optional<double> range_m) { readings_[k] = range_m; }

  /// Commands the wheels and tells the metrics.
  void command_wheels(const int8_t drive[controller::kNumWheels]);
  /// Commands the arm servos and tells the metrics.
  void command_arm(controller::ArmPose pose);

  /// Ends the run and collects its outputs.
  RunOutput finish(const Scenario& scenario);

 private:
  void log_row();

  const sim::WorldModel& model_;
  sim::WorldState state_;
  Metrics metrics_;
  std::optional<TraceWriter> trace_;
  std::array<std::optional<double>, controller::kNumSensors> readings_{};
  int64_t end_us_, step_us_, log_us_, next_log_us_;
};

/// CPU time the Mega's firmware spends in and around each Board call, beyond what the
/// sonar and the waits take: building and queueing the call's telemetry frame (about
/// 200 us at 16 MHz), converting an echo to a range, the algorithm's own glue. `*_setup_us`
/// is charged before the call takes effect (trigger, pin write), the rest after it.
/// Measured on the firmware ELF in firmware-in-the-loop (docs/timing.md); the native board
/// charges them to simulated time so native and firmware runs keep the same loop period
/// and the same instants of actuation. All in us.
struct FirmwareCosts {
  int64_t ping_setup_us = 25;         ///< From the call to the trigger's rising edge.
  int64_t ping_finish_us = 238;       ///< From the echo's fall to the return: no echo.
  int64_t ping_finish_echo_us = 263;  ///< The same with an echo (range conversion).
  int64_t wheels_setup_us = 95;       ///< set_wheels: up to the direction-pin write.
  int64_t wheels_us = 236;            ///< set_wheels: after it (the Wheels frame).
  int64_t arm_setup_us = 43;          ///< set_arm: up to the new pulse widths.
  int64_t arm_us = 218;               ///< set_arm: after them (the Arm frame).
  int64_t state_setup_us = 20;        ///< report_state: before the State frame.
  int64_t state_us = 215;             ///< report_state: the State frame.
  int64_t loop_us = 190;              ///< Between two loop() passes: the Loop frame.
  /// Servo frame, us: Timer1 at 50 Hz, started with the run LED (world t = 0), so frames
  /// start at whole multiples of it.
  int64_t servo_frame_us = 20000;
  /// Where in each frame the firmware writes new pulse widths, us: after the longest
  /// pulse. A pose set before that point rides the next frame, else the one after; the
  /// servos know it when that frame's pulse ends (docs/timing.md).
  int64_t servo_latch_us = 3000;
};

/// The costs of the shipped firmware (firmware/), as measured.
constexpr FirmwareCosts kFirmwareCosts{};

/// Runs a scenario natively: its algorithm, on the simulated board, for its duration.
RunOutput run_native(const Scenario& scenario, bool trace = true);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_RUNNER_H_
