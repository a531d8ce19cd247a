// The serial line's faults (`serial` `loss` and `delay`, docs/faults.md): which bytes
// between the firmware and the host are lost, and how late the others arrive. Native runs
// and firmware-in-the-loop ask the same object, so they agree on every start-up exchange:
// whether the host saw the Hello, whether the firmware got its Config.
#ifndef HRIBENCH_CORE_SERIAL_FAULT_H_
#define HRIBENCH_CORE_SERIAL_FAULT_H_

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "hribench/core/faults.h"
#include "hribench/sim/world.h"

namespace hribench::core {

/// Which way a byte goes on UART0.
enum class SerialDirection : uint8_t {
  kUp,    ///< Firmware to host: Hello, ConfigAck, the telemetry.
  kDown,  ///< Host to firmware: the Config frame.
};

/// The serial faults of one run. The draws come from two streams per boot of the firmware
/// (one per direction), seeded from one number drawn from the run's stream when the run
/// is made and from the boot's number: so the bytes of the start-up exchange after a reset
/// draw the same numbers in a native run (which has no telemetry) as in firmware-in-the-
/// loop (where the telemetry before the reset drew its own), and a run without serial
/// faults draws nothing.
class SerialLink {
 public:
  /// The serial faults among `faults`; draws one number from state.rng if there are any.
  SerialLink(const std::vector<FaultSpec>& faults, sim::WorldState& state);

  /// Whether any serial fault is listed.
  bool empty() const { return faults_.empty(); }

  /// The firmware starts boot number `boot` (0: the first, at power-on): both streams
  /// start again from that boot's seed.
  void start_boot(int boot);

  /// A byte sent at run time t_us in `direction`: nullopt when it is lost, else how late
  /// it arrives, us (the delay_ms of the delay faults in force, summed). Draws one number
  /// per listed loss fault, in force or not, so the stream does not depend on the windows.
  std::optional<int64_t> carry(SerialDirection direction, int64_t t_us);

 private:
  std::vector<FaultSpec> faults_;
  uint64_t seed_ = 0;
  std::mt19937_64 up_, down_;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_SERIAL_FAULT_H_
