#include "uart_model.h"

namespace hribench::fil {

namespace tm = controller::telemetry;

std::vector<uint8_t> UartModel::config_frame(const tm::Config& config) {
  tm::Frame f;
  f.type = tm::Type::kConfig;
  f.config = config;
  sent_ = config;
  uint8_t buf[tm::kMaxFrame];
  const uint8_t n = tm::encode(f, buf);
  return std::vector<uint8_t>(buf, buf + n);
}

bool UartModel::acknowledges(const tm::Frame& ack) const {
  const tm::Config want = send_config_ ? sent_ : tm::default_config();
  return ack.config_from_host == send_config_ && ack.config == want;
}

}  // namespace hribench::fil
