// Firmware-in-the-loop: the robot's firmware ELF run cycle by cycle on simavr (ATmega2560
// at 16 MHz) against the simulated world.
//
// Simulated parts sit at the firmware's pins (firmware/include/hribench/firmware/pins.h):
// six HC-SR04 (the echo line rises after the burst and falls after the round trip computed
// by sim::ping at the trigger), three L293D channels (direction inputs and enables become
// wheel commands), two servos (pulse widths become servo targets) and UART0 (telemetry in,
// the start-up configuration out). The world is driven through core::WorldDriver, so the
// trace, summary and events are scored exactly as a native run's (docs/fil.md).
#ifndef HRIBENCH_FIL_FIL_RUNNER_H_
#define HRIBENCH_FIL_FIL_RUNNER_H_

#include <cstdint>
#include <string>
#include <vector>

#include "hribench/controller/telemetry.h"
#include "hribench/core/input_error.h"
#include "hribench/core/scenario.h"
#include "hribench/core/world_driver.h"

namespace hribench::fil {

/// A firmware that cannot be loaded or does not behave (never starts, crashes): bad input
/// to the bench, reported as the message alone (it names the firmware file itself).
class FilError : public core::InputError {
 public:
  explicit FilError(const std::string& message) : core::InputError("", 0, 0, message) {}
};

/// What the harness saw besides the run's outputs.
struct FilStats {
  uint64_t cycles = 0;                   ///< AVR cycles simulated, boot included.
  double boot_s = 0.0;                   ///< AVR time from reset to the run LED, s.
  bool config_acked = false;             ///< The firmware acknowledged the configuration sent.
  bool config_from_host = false;         ///< Its ConfigAck said a host configuration is in force.
  controller::telemetry::Config config;  ///< The configuration the firmware acknowledged.
  uint32_t frames = 0;                   ///< Telemetry frames decoded.
  uint32_t rejected_frames = 0;          ///< Malformed telemetry frames.
  uint32_t dropped_frames = 0;           ///< Frames the firmware reported dropping (TX full).
  uint32_t pings = 0;                    ///< Triggers answered by the simulated HC-SR04s.
  uint32_t ping_mismatches = 0;  ///< Firmware-measured echoes more than 20 us off the model.
  /// Echoes (both sides heard one) the firmware measured, and how many of them it measured
  /// more than 4 us off the model (an edge interrupt held up, docs/fil.md).
  uint32_t echoes = 0;
  uint32_t echoes_off = 0;        ///< See echoes.
  uint32_t bad_triggers = 0;      ///< Trigger pulses shorter than 10 us, or while busy.
  uint32_t bad_servo_pulses = 0;  ///< Servo pulses outside 400..2600 us (ignored).
  /// Each boot's reset cause (the Hello's MCUSR bits, controller::telemetry::kReset*), the
  /// first the power-on.
  std::vector<uint8_t> reset_causes;
  uint32_t resets = 0;  ///< Resets during the run (brown-out, watchdog).
  /// Frames the host decoded behind the faulted serial line (`serial` faults; without them
  /// the same as frames).
  uint32_t host_frames = 0;
  uint32_t host_rejected_frames = 0;  ///< Frames the host lost to the line's faults.
};

/// A finished firmware-in-the-loop run.
struct FilOutput {
  core::RunOutput run;  ///< Same content as run_native's.
  FilStats stats;
};

class PtyLink;  // pty_link.h

/// How to run the firmware.
struct FilOptions {
  bool trace = true;        ///< Build trace.csv (off: faster, for tests and sweeps).
  bool send_config = true;  ///< Answer Hello with the scenario's Config; off: the firmware
                            ///< waits out kConfigTimeoutMs and runs its defaults.
  /// UART0 on this pseudo-terminal (fil --pty, pty_link.h): the run waits for a program to
  /// open it, the program's Config is the one sent (send_config is ignored), and after the
  /// run the firmware runs on until the program closes the port. Null: no pty.
  PtyLink* pty = nullptr;
  /// Every telemetry frame the firmware sends, in order, with its own timestamp (t_us, the
  /// firmware's clock), appended here when not null: what the firmware's cost measurements
  /// (docs/timing.md) read. Null: not kept.
  std::vector<controller::telemetry::Frame>* frames = nullptr;
};

/// Runs `scenario` with the firmware at `elf_path`: sends the scenario's algorithm and
/// parameters as the start-up configuration, starts the world's clock when the firmware
/// lights its run LED, and stops after scenario.duration_s. Throws FilError when the ELF
/// cannot be loaded or the firmware misbehaves (never starts, rejects the configuration,
/// crashes); nothing is written.
FilOutput run_fil(const core::Scenario& scenario, const std::string& elf_path,
                  const FilOptions& options = {});

}  // namespace hribench::fil

#endif  // HRIBENCH_FIL_FIL_RUNNER_H_
