// Frames as the firmware sends them, for the lab tests.
#ifndef HRIBENCH_TESTS_LAB_LAB_TEST_SUPPORT_H_
#define HRIBENCH_TESTS_LAB_LAB_TEST_SUPPORT_H_

#include <cstdint>
#include <string>

#include "hribench/controller/telemetry.h"

namespace hribench::lab::test {

namespace tm = controller::telemetry;

/// The wire bytes of `f`.
inline std::string wire(const tm::Frame& f) {
  uint8_t buf[tm::kMaxFrame];
  const uint8_t n = tm::encode(f, buf);
  return std::string(reinterpret_cast<const char*>(buf), n);
}

inline tm::Frame hello() {
  tm::Frame f;
  f.type = tm::Type::kHello;
  f.protocol_version = tm::kProtocolVersion;
  f.num_algorithms = controller::kNumAlgorithms;
  f.config_timeout_ms = tm::kConfigTimeoutMs;
  return f;
}

inline tm::Frame timed(tm::Type type, uint32_t t_us) {
  tm::Frame f;
  f.type = type;
  f.t_us = t_us;
  return f;
}

inline tm::Frame wheels(uint32_t t_us, int8_t a, int8_t b, int8_t c) {
  tm::Frame f = timed(tm::Type::kWheels, t_us);
  f.drive[0] = a;
  f.drive[1] = b;
  f.drive[2] = c;
  return f;
}

inline tm::Frame ping(uint32_t t_us, uint8_t sensor, uint16_t echo_us) {
  tm::Frame f = timed(tm::Type::kPing, t_us);
  f.sensor = sensor;
  f.echo_us = echo_us;
  return f;
}

inline tm::Frame ack(const tm::Config& config) {
  tm::Frame f;
  f.type = tm::Type::kConfigAck;
  f.config = config;
  f.config_from_host = true;
  return f;
}

}  // namespace hribench::lab::test

#endif  // HRIBENCH_TESTS_LAB_LAB_TEST_SUPPORT_H_
