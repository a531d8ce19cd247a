// controller::Board on the real Arduino Mega 2560: six HC-SR04, two L293D, two MG995 and
// telemetry on UART0. Every blocking call sleeps the CPU (idle mode) between interrupts,
// which saves power on the robot and lets the simulator skip idle cycles.
#ifndef HRIBENCH_FIRMWARE_MEGA_BOARD_H_
#define HRIBENCH_FIRMWARE_MEGA_BOARD_H_

#include <stdint.h>

#include "hribench/controller/board.h"
#include "hribench/controller/telemetry.h"

namespace hribench {
namespace firmware {

/// Microseconds since clock_begin(), from Timer5 (0.5 us ticks) extended by its overflow
/// interrupt; wraps at 2^32 us. Safe to call with interrupts on or off.
uint32_t clock_us();

/// Starts the Timer5 clock.
void clock_begin();

/// Sleeps (idle mode) until the next interrupt. Call with interrupts enabled.
void idle();

/// The watchdog period, ms: 250 (WDTO_250MS). The longest the firmware goes between two
/// feeds when healthy is one ping without an echo, kEchoRiseTimeoutUs + kEchoFallTimeoutUs
/// = 65 ms (waits and the config window feed it at every 1 ms Timer0 wake-up), so 250 ms
/// leaves a factor of almost four for the watchdog oscillator's spread over supply and
/// temperature, while a hung loop leaves the base driving for at most a quarter second
/// (docs/faults.md). The host bench models the same period (core/mcu_fault.h).
constexpr uint16_t kWatchdogMs = 250;

/// Starts the watchdog at kWatchdogMs; from then on a loop that stops feeding it resets
/// the part.
void watchdog_begin();

/// Feeds the watchdog. Called by every blocking Board call and each loop pass, never from
/// an interrupt, so only a firmware that still makes progress keeps it fed.
void feed_watchdog();

/// Firmware-in-the-loop's fault hook: while the harness holds this non-zero the firmware
/// spins in clock_us() (an `mcu stall`: a hung loop that no longer feeds the watchdog).
/// Nothing on a real board writes it, so there it is always 0.
extern "C" volatile uint8_t hribench_fil_hang;

/// Stops the wheels at once (direction inputs low, enables high: braked), whatever state
/// the pins were in. The first thing the firmware does after any reset.
void stop_motors();

/// Sends telemetry frames on UART0 without ever blocking: a frame that does not fit the
/// transmit buffer is dropped and counted, and a kDropped frame reports the count later.
class TelemetryLink {
 public:
  /// Encodes and queues a frame (t_us is left as given).
  void send(const controller::telemetry::Frame& frame);

 private:
  uint16_t dropped_ = 0;
};

/// The board layer. begin() claims the pins and timers; then the algorithm drives it.
class MegaBoard final : public controller::Board {
 public:
  explicit MegaBoard(TelemetryLink& link) : link_(link) {}

  /// Configures the pins, Timer1 (servos), Timer4 (motor enables), Timer5 (clock) and the
  /// echo interrupts. Leaves the wheels braked and the arm upright.
  void begin();

  uint32_t now_us() override { return clock_us(); }
  uint32_t ping_echo_us(uint8_t sensor) override;
  void set_wheels(const int8_t drive[controller::kNumWheels]) override;
  void set_arm(controller::ArmPose pose) override;
  void wait_ms(uint16_t ms) override;
  void report_state(controller::Phase phase, uint8_t sensor) override;

  /// Lights the run LED (pin 13) and starts the servo frames (Timer1): firmware-in-the-loop
  /// starts its world clock at this edge.
  void signal_run();

 private:
  TelemetryLink& link_;
};

/// Echo must rise within this long after the trigger or the ping returns 0, us. A
/// healthy HC-SR04 raises it about 0.5 ms after the trigger.
constexpr uint32_t kEchoRiseTimeoutUs = 5000;
/// Longest echo pulse waited for, us; the module's own no-echo pulse is about 38 ms.
constexpr uint32_t kEchoFallTimeoutUs = 60000;
/// Trigger pulse width, us (the HC-SR04 needs at least 10).
constexpr uint32_t kTriggerUs = 10;

}  // namespace firmware
}  // namespace hribench

#endif  // HRIBENCH_FIRMWARE_MEGA_BOARD_H_
