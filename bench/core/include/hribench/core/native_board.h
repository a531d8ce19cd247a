// The native board: the controller's Board port on the simulated world, as the firmware's
// MegaBoard is the port on the real Mega (ArduPilot's HAL and SITL). Every call that takes
// time on a Mega advances the world by that time (FirmwareCosts), and arm poses reach the
// servos on the firmware's 50 Hz frames.
#ifndef HRIBENCH_CORE_NATIVE_BOARD_H_
#define HRIBENCH_CORE_NATIVE_BOARD_H_

#include <cstdint>
#include <deque>
#include <vector>

#include "hribench/controller/actuation.h"
#include "hribench/controller/board.h"
#include "hribench/controller/telemetry.h"
#include "hribench/core/algorithm_costs.h"
#include "hribench/core/mcu_fault.h"
#include "hribench/core/world_driver.h"

namespace hribench::core {

/// CPU time the Mega's firmware spends in and around each Board call, beyond what the
/// sonar and the waits take: building and queueing the call's telemetry frame (about
/// 200 us at 16 MHz), converting an echo to a range, the algorithm's own glue. `*_setup_us`
/// is charged before the call takes effect (trigger, pin write), the rest after it.
/// Measured on the firmware ELF in firmware-in-the-loop (docs/timing.md); the native board
/// charges them to simulated time so native and firmware runs keep the same loop period
/// and the same instants of actuation. All in us.
struct FirmwareCosts {
  int64_t ping_setup_us = 25;  ///< From the call to the trigger's rising edge.
  /// From the echo's fall to the return: no echo. Measured on the ping-to-ping segments
  /// after a silent ping (tests/fil/fil_costs_test.cpp, every algorithm on standing-person
  /// and paper-s1, 2,013 pings): FIL 6.4 us shorter than the 238 charged before (each
  /// algorithm's mean 5.4 - 7.4 us); with 232 the mean left is -0.4 us, sd 3.6 us.
  int64_t ping_finish_us = 232;
  /// The same after an echo (the range conversion). Measured the same way, 491 pings: FIL
  /// 10.6 us longer than the 263 charged before (each threshold algorithm's and ssm's mean
  /// 8.7 - 12.0 us; potential-field's 11 us more are its own, AlgorithmCosts::echo_us); with
  /// 274 the mean left is -0.5 us, sd 4.8 us.
  int64_t ping_finish_echo_us = 274;
  int64_t wheels_setup_us = 95;  ///< set_wheels: up to the direction-pin write.
  int64_t wheels_us = 236;       ///< set_wheels: after it (the Wheels frame).
  int64_t arm_setup_us = 43;     ///< set_arm: up to the new pulse widths.
  int64_t arm_us = 218;          ///< set_arm: after them (the Arm frame).
  int64_t state_setup_us = 20;   ///< report_state: before the State frame.
  int64_t state_us = 215;        ///< report_state: the State frame.
  int64_t loop_us = 190;         ///< Between two loop() passes: the Loop frame.
  /// Servo frame, us: Timer1 at 50 Hz, started with the run LED (world t = 0), so frames
  /// start at whole multiples of it. Default: the firmware's, controller::kServoFrameUs.
  int64_t servo_frame_us = controller::kServoFrameUs;
  /// Where in each frame the firmware writes new pulse widths, us: after the longest
  /// pulse. A pose set before that point rides the next frame, else the one after; the
  /// servos know it when that frame's pulse ends (docs/timing.md). Default: the
  /// firmware's, controller::kServoLatchUs.
  int64_t servo_latch_us = controller::kServoLatchUs;
};

/// The costs of the shipped firmware (firmware/), as measured.
constexpr FirmwareCosts kFirmwareCosts{};

/// The controller's Board on the simulated world. Each call that takes time on a Mega
/// advances the world by that time (`costs`), and a new arm pose reaches the servos as it
/// does from the firmware's Timer1: at the end of the first 50 Hz pulse of the new width.
class NativeBoard final : public controller::Board {
 public:
  /// `world` must outlive the board.
  explicit NativeBoard(WorldDriver& world, const FirmwareCosts& costs = kFirmwareCosts)
      : world_(world), costs_(costs) {}

  uint32_t now_us() override { return static_cast<uint32_t>(world_.now_us()); }
  /// Triggers sensor `sensor`; the world moves through the burst, the round trip and the
  /// firmware's conversion. Returns the echo pulse, us (0: the run ended).
  uint32_t ping_echo_us(uint8_t sensor) override;
  void set_wheels(const int8_t drive[controller::kNumWheels]) override;
  /// Queues the pose for the next servo frame that can still carry it.
  void set_arm(controller::ArmPose pose) override;
  void wait_ms(uint16_t ms) override { advance(int64_t{ms} * 1000); }
  void report_state(controller::Phase phase, uint8_t sensor) override;
  bool running() override { return !world_.finished() && !down_; }

  /// The running algorithm's arithmetic (algorithm_costs.h), charged from the next pass
  /// on. Default: none.
  void set_algorithm_costs(const AlgorithmCosts& costs) { algorithm_ = costs; }
  /// Starts a loop() pass: its AlgorithmCosts::pass_start_us.
  void begin_pass();
  /// Ends a loop() pass: a decision no call followed, AlgorithmCosts::pass_end_us, the
  /// firmware's Loop frame, then its cost (FirmwareCosts::loop_us).
  void end_pass();

  /// Keeps in `out` (null: keeps none; it must outlive the board) the telemetry frames the
  /// firmware would send for the calls made on this board: Ping, Wheels, Arm, State and
  /// Loop, each stamped in world us where the firmware reads its clock for it (a Ping at
  /// the trigger's fall, Wheels and Arm after the pin and register writes, State before
  /// its frame, Loop at the end of the pass). Compared with a FIL run's frames it shows,
  /// segment by segment, what time the model does not charge (tests/fil, docs/timing.md).
  void record_frames(std::vector<controller::telemetry::Frame>* out) { frames_ = out; }

  /// Advances the world by dt_us, handing the servos each pose when its pulse ends. With
  /// mcu faults attached, a reset or stall that falls in the interval acts at its time.
  void advance(int64_t dt_us);

  /// Lets the run's mcu faults act on this board (`mcu` must outlive it).
  void attach(McuFaults& mcu) { mcu_ = &mcu; }
  /// Whether the part has reset (a brown-out, or the watchdog after a stall) and the
  /// algorithm's pass must end: every call returns at once, without time, until reboot().
  bool down() const { return down_; }
  /// The firmware's start-up after the reset (mcu_fault.h): the world runs with the outputs
  /// off until the run LED, the servo frames start again there (with the upright pose
  /// begin() writes) and the mcu fault's window closes. Returns the boot's configuration.
  Boot reboot();

 private:
  /// Appends `f` stamped `in_us` from now (frames are recorded).
  void record(controller::telemetry::Frame f, int64_t in_us = 0);
  /// Charges the algorithm's arithmetic due before a call of `kind` (kWheels, kArm,
  /// kState) in the pass: its decision after the sweep, or the work after that. Returns
  /// a negative decision (AlgorithmCosts' signed fields), us, for the call to take off its
  /// own setup; 0 when it charged or had nothing to charge.
  int64_t compute_before(controller::telemetry::Type kind);
  /// Advances to end_us without asking the mcu faults.
  void advance_plain(int64_t end_us);
  /// The part resets now: the outputs drop, pending servo poses are lost.
  void reset_now(size_t fault_index);

  struct PendingPose {
    int64_t latch_us;  ///< Frame start that latches the pose.
    int64_t apply_us;  ///< End of that frame's pulse: the servos act on it.
    controller::ArmPose pose;
  };

  WorldDriver& world_;
  const FirmwareCosts& costs_;
  std::deque<PendingPose> pending_;
  controller::ArmPose latched_ = controller::kArmUpright;
  McuFaults* mcu_ = nullptr;
  bool down_ = false;
  int boots_ = 0;                // boots after the first
  int64_t reset_us_ = 0;         // of the last reset
  size_t reset_fault_ = 0;       // the mcu fault that caused it
  int64_t frame_origin_us_ = 0;  // where the servo frames start: the last run LED
  std::vector<controller::telemetry::Frame>* frames_ = nullptr;  // record_frames()
  AlgorithmCosts algorithm_;                                     // set_algorithm_costs()
  // the pass so far: a ping made, a reading under decide_within_mm, calls after the sweep
  bool swept_ = false;
  bool near_ = false;
  int calls_after_sweep_ = 0;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_NATIVE_BOARD_H_
