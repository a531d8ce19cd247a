// The native model of the microcontroller's faults (`mcu` `reset` and `stall`) and of the
// firmware's start-up (docs/faults.md): when the part resets, what its outputs do, how
// long it takes to run the algorithm again and with which configuration. The timing is
// the firmware's, measured on the ELF in firmware-in-the-loop (docs/timing.md), as
// FirmwareCosts is for the loop.
#ifndef HRIBENCH_CORE_MCU_FAULT_H_
#define HRIBENCH_CORE_MCU_FAULT_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "hribench/controller/telemetry.h"
#include "hribench/core/scenario.h"
#include "hribench/core/serial_fault.h"
#include "hribench/core/world_driver.h"

namespace hribench::core {

/// The firmware's start-up from a reset to its run LED, us (measured in firmware-in-the-
/// loop: docs/timing.md). The start-up exchange's wire time follows the frames' lengths, so
/// an algorithm with another number of parameters (a longer or shorter Config) boots in
/// its own time; the rest is measured on the shipped firmware.
struct BootTiming {
  /// From the reset to the opening of the config window (Hello queued): the C runtime,
  /// Serial.begin, MegaBoard::begin.
  int64_t to_window_us = 197;
  /// One byte on the wire, ns: 10 bits (8N1) at controller::telemetry::kBaud (115200),
  /// 86806 ns (86805 after the integer division).
  int64_t byte_ns = int64_t{10} * 1'000'000'000 / controller::telemetry::kBaud;
  /// From the Config's last byte in to its decoding and check: the rest of the 2429 us that
  /// protocol 1 measured after its 21 bytes (Hello 9, Config 12) of wire time.
  int64_t decode_us = 606;
  /// The config window, us: controller::telemetry::kConfigTimeoutMs.
  int64_t window_us = int64_t{controller::telemetry::kConfigTimeoutMs} * 1000;
  /// Past the window's end when no Config came: the firmware sees the time up at its next
  /// wake-up (the 1 ms Timer0 tick), on average half a tick late.
  int64_t window_late_us = 512;
  /// From the configuration decided to the run LED, the part that does not grow with the
  /// parameters: the firmware drains its transmit buffer before the run LED (the
  /// ConfigAck's wire time, ack_us, follows), and the rest of that path is
  /// to_run_us + per_param_us per parameter pair of the configuration in force. Fitted by
  /// least squares on the firmware ELF in firmware-in-the-loop (a reset at 2.5 s of
  /// scenarios/faults/reset-during-approach.yaml): 3, 4, 5 and 8 parameters
  /// (potential-field, the paper's two, nearest-first, ssm) boot within 20 us of the fit.
  int64_t to_run_us = 132;
  /// The start-up's cost of each parameter pair beyond its wire time, us: its checking,
  /// its copy into the ConfigAck and the pair's encoding (the decoding as it arrives is
  /// in decode_us, measured with four).
  int64_t per_param_us = 205;

  /// From the window's opening to a Config decoded, us, when the host answers the Hello at
  /// once: the Hello's `hello_bytes` out and the Config's `config_bytes` in, then
  /// decode_us. For the paper's algorithms (four parameters: Hello 9 bytes, Config 26)
  /// 3038 + 606 = 3644 us.
  constexpr int64_t config_us(int hello_bytes, int config_bytes) const {
    return (hello_bytes + config_bytes) * byte_ns / 1000 + decode_us;
  }

  /// From the configuration decided to the run LED, us, for a configuration of
  /// `num_params` parameters whose ConfigAck is `ack_bytes` long: the ConfigAck leaves the
  /// transmit buffer before the LED lights. For the paper's algorithms (four parameters,
  /// ConfigAck 27 bytes) 132 + 820 + 2343 = 3295 us.
  constexpr int64_t ack_us(int num_params, int ack_bytes) const {
    return to_run_us + per_param_us * num_params + ack_bytes * byte_ns / 1000;
  }
};

/// The shipped firmware's start-up, as measured.
constexpr BootTiming kBootTiming{};

/// The watchdog's timeout, us: WDTO_250MS is 32768 cycles of the 128 kHz watchdog
/// oscillator, 256 ms (firmware::kWatchdogMs; simavr times it the same way).
constexpr int64_t kWatchdogTimeoutUs = 256'000;

/// How one boot of the firmware turns out.
struct Boot {
  controller::telemetry::Config config;  ///< What it runs.
  bool config_from_host = false;         ///< From the host's Config, else its defaults.
  int64_t to_run_us = 0;                 ///< From the reset to the run LED, us.
};

/// An mcu fault that acts now.
struct McuEvent {
  enum class Kind : uint8_t {
    kReset,  ///< A brown-out reset: the outputs drop and the firmware reboots.
    kStall,  ///< The loop hangs for stall_us, or until the watchdog resets the part.
  };
  Kind kind = Kind::kReset;
  int64_t t_us = 0;      ///< When, run time.
  size_t index = 0;      ///< The fault's place in the scenario's faults list.
  int64_t stall_us = 0;  ///< kStall: for_ms, us.
};

/// One run's mcu and serial faults, natively: the events in time order and each boot's
/// outcome. Native board and runner (native_board.h, runner.h) consult it.
class McuFaults {
 public:
  /// The scenario's mcu and serial faults; draws from world.state().rng only when the run
  /// has serial faults (SerialLink).
  McuFaults(const Scenario& scenario, WorldDriver& world, const BootTiming& timing = kBootTiming);

  /// Whether the run has no mcu and no serial fault (then nothing here changes a run).
  bool empty() const { return events_.empty() && serial_.empty(); }

  /// The first event at or after from_us and before until_us, taken off the list.
  std::optional<McuEvent> take_event(int64_t from_us, int64_t until_us);

  /// Boot number `boot` (0 at power-on, before run time 0) after a reset at run time
  /// reset_us: the start-up exchange over the faulted line decides the configuration and
  /// the time to the run LED.
  Boot boot(int boot, int64_t reset_us);

  const BootTiming& timing() const { return timing_; }

 private:
  controller::telemetry::Config wanted_;
  BootTiming timing_;
  SerialLink serial_;
  std::vector<McuEvent> events_;  // in time order
};

/// Bytes on the wire of a Hello frame and of the Config frame carrying `config`.
int hello_frame_bytes();
/// See hello_frame_bytes.
int config_frame_bytes(const controller::telemetry::Config& config);
/// Bytes on the wire of the ConfigAck frame acknowledging `config` (one more than its
/// Config: the ConfigAck says where the configuration came from).
int config_ack_frame_bytes(const controller::telemetry::Config& config);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_MCU_FAULT_H_
