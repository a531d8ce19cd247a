// The host end of UART0 (fil/src/uart_model.h), without a firmware: bytes the firmware
// would send become frames, the Config frame decodes to what was sent, and a ConfigAck is
// accepted only when it reports that configuration.
#include "uart_model.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/controller/paper_algorithms.h"

namespace hribench::fil {
namespace {

namespace tm = controller::telemetry;

std::vector<uint8_t> encoded(const tm::Frame& f) {
  uint8_t buf[tm::kMaxFrame];
  const uint8_t n = tm::encode(f, buf);
  return std::vector<uint8_t>(buf, buf + n);
}

tm::Config scenario_config() {
  using P = controller::PaperParam;
  tm::Config c;
  c.algorithm = controller::AlgorithmId::kBaseFirst;
  c.params = controller::algorithm_defaults(c.algorithm);
  c.params.value[static_cast<uint8_t>(P::kSafeDistanceMm)] = 750;
  c.params.value[static_cast<uint8_t>(P::kArmHoldMs)] = 150;
  c.params.value[static_cast<uint8_t>(P::kBaseHoldMs)] = 400;
  c.params.value[static_cast<uint8_t>(P::kArmMapping)] = 1;  // paper
  return c;
}

TEST(UartModel, FirmwareBytesBecomeFrames) {
  UartModel uart(true);
  tm::Frame ping;
  ping.type = tm::Type::kPing;
  ping.t_us = 123456;
  ping.sensor = 4;
  ping.echo_us = 2900;
  std::vector<uint8_t> bytes = encoded(ping);
  // a stray byte first: skipped while looking for SYNC
  bytes.insert(bytes.begin(), 0x00);
  int got = 0;
  tm::Frame f;
  for (const uint8_t b : bytes) got += uart.receive(b, &f);
  ASSERT_EQ(got, 1);
  EXPECT_EQ(f.type, tm::Type::kPing);
  EXPECT_EQ(f.t_us, 123456u);
  EXPECT_EQ(f.sensor, 4);
  EXPECT_EQ(f.echo_us, 2900);
  EXPECT_EQ(uart.frames(), 1u);
  EXPECT_EQ(uart.rejected(), 0u);
}

TEST(UartModel, ConfigFrameCarriesTheConfigurationAndItsAckIsChecked) {
  UartModel uart(true);
  EXPECT_TRUE(uart.sends_config());
  const std::vector<uint8_t> bytes = uart.config_frame(scenario_config());
  tm::Decoder d;
  tm::Frame f;
  bool done = false;
  for (const uint8_t b : bytes) done = d.feed(b, &f);
  ASSERT_TRUE(done);
  EXPECT_EQ(f.type, tm::Type::kConfig);
  EXPECT_TRUE(f.config == scenario_config());

  tm::Frame ack;
  ack.type = tm::Type::kConfigAck;
  ack.config = scenario_config();
  ack.config_from_host = true;
  EXPECT_TRUE(uart.acknowledges(ack));
  // the firmware fell back to its defaults, or changed one field
  ack.config_from_host = false;
  EXPECT_FALSE(uart.acknowledges(ack));
  ack.config_from_host = true;
  ack.config.params.value[static_cast<uint8_t>(controller::PaperParam::kBaseHoldMs)] = 401;
  EXPECT_FALSE(uart.acknowledges(ack));
}

TEST(UartModel, WithoutAConfigTheFirmwareDefaultsMustBeAcknowledged) {
  UartModel uart(false);
  EXPECT_FALSE(uart.sends_config());
  tm::Frame ack;
  ack.type = tm::Type::kConfigAck;
  ack.config = tm::default_config();  // a decoded ack holds every parameter
  ack.config_from_host = false;
  EXPECT_TRUE(uart.acknowledges(ack));
  ack.config_from_host = true;
  EXPECT_FALSE(uart.acknowledges(ack));
  ack.config_from_host = false;
  ack.config.algorithm = controller::AlgorithmId::kBaseFirst;
  EXPECT_FALSE(uart.acknowledges(ack));
}

}  // namespace
}  // namespace hribench::fil
