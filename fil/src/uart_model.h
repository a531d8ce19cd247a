// UART0 as the host sees it: the firmware's telemetry bytes come in and become frames, the
// start-up configuration goes out, and the firmware's acknowledgement is checked against
// what was sent.
#ifndef HRIBENCH_FIL_UART_MODEL_H_
#define HRIBENCH_FIL_UART_MODEL_H_

#include <cstdint>
#include <vector>

#include "hribench/controller/telemetry.h"

namespace hribench::fil {

/// The host end of the telemetry link.
class UartModel {
 public:
  /// `send_config`: whether the host answers Hello with a Config frame; without one the
  /// firmware runs its defaults.
  explicit UartModel(bool send_config) : send_config_(send_config) {}

  /// Whether Hello is to be answered with a Config frame.
  bool sends_config() const { return send_config_; }
  /// Consumes one byte the firmware transmitted; true when `out` now holds a complete frame.
  bool receive(uint8_t byte, controller::telemetry::Frame* out) { return decoder_.feed(byte, out); }
  /// The bytes of the Config frame carrying `config`, to feed to the firmware's receiver;
  /// remembers `config` for acknowledges().
  std::vector<uint8_t> config_frame(const controller::telemetry::Config& config);
  /// Whether a ConfigAck frame reports the configuration the host expects in force: the one
  /// sent, from the host, or the firmware's defaults when the host sends none.
  bool acknowledges(const controller::telemetry::Frame& ack) const;

  /// Frames decoded so far.
  uint32_t frames() const { return decoder_.frames(); }
  /// Malformed frames rejected so far.
  uint32_t rejected() const { return decoder_.rejected(); }

 private:
  bool send_config_;
  controller::telemetry::Decoder decoder_;
  controller::telemetry::Config sent_;
};

}  // namespace hribench::fil

#endif  // HRIBENCH_FIL_UART_MODEL_H_
