#include "hribench/core/mcu_fault.h"

#include <algorithm>
#include <cmath>

namespace hribench::core {
namespace {

namespace tm = controller::telemetry;

int64_t to_us(double s) {
  return std::llround(s * 1e6);
}

// the bytes of a `type` frame carrying `config` (which only Config and ConfigAck encode)
int encoded_bytes(tm::Type type, const tm::Config& config) {
  tm::Frame f;
  f.type = type;
  f.config = config;
  uint8_t buf[tm::kMaxFrame];
  return tm::encode(f, buf);
}

}  // namespace

int hello_frame_bytes() {
  return encoded_bytes(tm::Type::kHello, tm::Config());
}

int config_frame_bytes(const tm::Config& config) {
  return encoded_bytes(tm::Type::kConfig, config);
}

int config_ack_frame_bytes(const tm::Config& config) {
  return encoded_bytes(tm::Type::kConfigAck, config);
}

McuFaults::McuFaults(const Scenario& scenario, WorldDriver& world, const BootTiming& timing)
    : timing_(timing), serial_(scenario.faults, world.state()) {
  wanted_.algorithm = scenario.robot.algorithm;
  wanted_.params = scenario.params();
  for (size_t i = 0; i < scenario.faults.size(); ++i) {
    const FaultSpec& f = scenario.faults[i];
    if (f.target != FaultTarget::kMcu) continue;
    McuEvent e;
    e.kind = f.type == FaultType::kReset ? McuEvent::Kind::kReset : McuEvent::Kind::kStall;
    e.t_us = to_us(f.at_s);
    e.index = i;
    e.stall_us = std::llround(f.for_ms * 1e3);
    events_.push_back(e);
  }
  std::stable_sort(events_.begin(), events_.end(),
                   [](const McuEvent& a, const McuEvent& b) { return a.t_us < b.t_us; });
}

std::optional<McuEvent> McuFaults::take_event(int64_t from_us, int64_t until_us) {
  // an event whose time passed while the part was down (rebooting) is lost with it
  while (!events_.empty() && events_.front().t_us < from_us) events_.erase(events_.begin());
  if (events_.empty() || events_.front().t_us >= until_us) return std::nullopt;
  const McuEvent e = events_.front();
  events_.erase(events_.begin());
  return e;
}

Boot McuFaults::boot(int boot, int64_t reset_us) {
  // the start-up exchange: the Hello out, then (if the host saw it) the Config in. Each
  // byte is judged by the faults in force at the reset (the first boot: run time 0), so
  // firmware-in-the-loop draws the same numbers for the same bytes
  const int64_t t_us = std::max<int64_t>(reset_us, 0);
  bool arrived = true;
  int64_t up_us = 0, down_us = 0;
  if (!serial_.empty()) {
    serial_.start_boot(boot);
    for (int b = 0; b < hello_frame_bytes() && arrived; ++b) {
      const std::optional<int64_t> d = serial_.carry(SerialDirection::kUp, t_us);
      arrived = d.has_value();
      if (d) up_us = std::max(up_us, *d);
    }
    for (int b = 0; b < config_frame_bytes(wanted_) && arrived; ++b) {
      const std::optional<int64_t> d = serial_.carry(SerialDirection::kDown, t_us);
      arrived = d.has_value();
      if (d) down_us = std::max(down_us, *d);
    }
  }
  const int64_t decoded_us =
      timing_.config_us(hello_frame_bytes(), config_frame_bytes(wanted_)) + up_us + down_us;
  Boot out;
  out.config_from_host = arrived && decoded_us < timing_.window_us;
  out.config = out.config_from_host ? wanted_ : tm::default_config();
  out.to_run_us = timing_.to_window_us +
                  (out.config_from_host ? decoded_us : timing_.window_us + timing_.window_late_us) +
                  timing_.ack_us(out.config.params.count, config_ack_frame_bytes(out.config));
  return out;
}

}  // namespace hribench::core
