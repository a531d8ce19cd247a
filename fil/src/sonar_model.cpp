#include "sonar_model.h"

#include <cmath>
#include <cstdlib>

#include "hribench/controller/telemetry.h"

namespace hribench::fil {

void SonarModel::trigger_rose(int sensor, uint64_t cycle) {
  trigger_rise_[sensor] = cycle;
}

bool SonarModel::fires(int sensor, uint64_t cycle) const {
  return !busy_ && cycle - trigger_rise_[sensor] >= kMinTriggerCycles;
}

uint64_t SonarModel::start_echo(int sensor, double burst_s, int64_t echo_us) {
  busy_ = true;
  sensor_ = sensor;
  echo_us_ = echo_us;
  return static_cast<uint64_t>(std::llround(burst_s * static_cast<double>(kAvrHz)));
}

void SonarModel::end_echo() {
  model_echo_[sensor_] = controller::telemetry::echo_field(static_cast<uint32_t>(echo_us_));
  busy_ = false;
}

bool SonarModel::agrees(int sensor, uint16_t firmware_echo) const {
  namespace tm = controller::telemetry;
  const uint16_t model = model_echo_[sensor];
  if (model == tm::kEchoNone || firmware_echo == tm::kEchoNone) return model == firmware_echo;
  return std::abs(int{model} - int{firmware_echo}) <= kEchoToleranceUs;
}

int SonarModel::echo_error_us(int sensor, uint16_t firmware_echo) const {
  namespace tm = controller::telemetry;
  const uint16_t model = model_echo_[sensor];
  if (model == tm::kEchoNone || firmware_echo == tm::kEchoNone) return -1;
  return std::abs(int{model} - int{firmware_echo});
}

}  // namespace hribench::fil
