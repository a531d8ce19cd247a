// fil --pty's link on its own: waiting for the open, bytes both ways, the Config the program
// sends, the program closing the port. The test plays the program (hribench record).
#include "hribench/fil/pty_link.h"

#include "hribench/controller/algorithms.h"

#include <chrono>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace hribench::fil {
namespace {

namespace tm = controller::telemetry;

TEST(PtyLink, WaitsForTheOpenThenCarriesBytesBothWays) {
  PtyLink link;
  ASSERT_EQ(link.path().rfind("/dev/", 0), 0u) << link.path();
  EXPECT_FALSE(link.wait_for_open(0.05));  // nobody has opened it yet

  const int fd = ::open(link.path().c_str(), O_RDWR | O_NOCTTY);
  ASSERT_GE(fd, 0);
  ASSERT_TRUE(link.wait_for_open(1.0));
  EXPECT_FALSE(link.host_closed());

  // the firmware's bytes reach the program
  for (const uint8_t b : {0xA5, 0x0D, 0x0A, 0x00}) link.send(b);
  EXPECT_TRUE(link.exchange(0.0, false).empty());
  uint8_t got[8] = {};
  pollfd p{fd, POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 1000), 1);
  ASSERT_EQ(::read(fd, got, sizeof got), 4);  // raw: no CR/LF translation
  EXPECT_EQ(got[1], 0x0D);
  EXPECT_EQ(got[2], 0x0A);

  // the program's Config reaches the firmware, and the link knows what was asked for
  tm::Frame config;
  config.type = tm::Type::kConfig;
  config.config.algorithm = controller::AlgorithmId::kBaseFirst;
  config.config.params = controller::algorithm_defaults(controller::AlgorithmId::kBaseFirst);
  uint8_t wire[tm::kMaxFrame];
  const uint8_t n = tm::encode(config, wire);
  ASSERT_EQ(::write(fd, wire, n), n);
  std::vector<uint8_t> in;
  for (int i = 0; i < 100 && in.size() < n; ++i) {
    const std::vector<uint8_t> more = link.exchange(0.0, false);
    in.insert(in.end(), more.begin(), more.end());
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(in, std::vector<uint8_t>(wire, wire + n));
  ASSERT_TRUE(link.host_config());
  tm::Frame ack;
  ack.type = tm::Type::kConfigAck;
  ack.config = config.config;
  ack.config_from_host = true;
  EXPECT_TRUE(link.acknowledges(ack));
  ack.config_from_host = false;  // the firmware fell back to its defaults
  EXPECT_FALSE(link.acknowledges(ack));

  // the program closes the port: the link sees it
  ::close(fd);
  link.exchange(0.0, false);
  EXPECT_TRUE(link.host_closed());
}

TEST(PtyLink, PacingHoldsTheAvrToWallTime) {
  PtyLink link;
  const int fd = ::open(link.path().c_str(), O_RDWR | O_NOCTTY);
  ASSERT_TRUE(link.wait_for_open(1.0));
  const auto t0 = std::chrono::steady_clock::now();
  link.exchange(0.2, true);  // 0.2 s of AVR time since the reset
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(waited_s, 0.15);
  EXPECT_LT(waited_s, 1.0);
  ::close(fd);
}

}  // namespace
}  // namespace hribench::fil
