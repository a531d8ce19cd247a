// The telemetry protocol shared by the firmware and the host: framing, checksum, the
// decoder's rejection of malformed frames and its resynchronisation.
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "hribench/controller/paper_algorithms.h"
#include "hribench/controller/telemetry.h"

namespace hribench::controller::telemetry {
namespace {

// the textbook bit-serial CRC-8 (polynomial x^8 + x^2 + x + 1, initial 0)
uint8_t reference_crc8(const std::vector<uint8_t>& bytes) {
  uint8_t crc = 0;
  for (uint8_t b : bytes) {
    crc ^= b;
    for (int i = 0; i < 8; ++i) crc = (crc & 0x80) ? uint8_t((crc << 1) ^ 0x07) : uint8_t(crc << 1);
  }
  return crc;
}

// the id of a paper parameter
uint8_t id(PaperParam p) {
  return static_cast<uint8_t>(p);
}

std::vector<uint8_t> encoded(const Frame& f) {
  uint8_t buf[kMaxFrame];
  const uint8_t n = encode(f, buf);
  return {buf, buf + n};
}

// feeds bytes and collects every frame the decoder completes
std::vector<Frame> decode_all(Decoder& d, const std::vector<uint8_t>& bytes) {
  std::vector<Frame> out;
  for (uint8_t b : bytes) {
    Frame f;
    if (d.feed(b, &f)) out.push_back(f);
  }
  return out;
}

Frame ping_frame(uint32_t t_us, uint8_t sensor, uint16_t echo_us) {
  Frame f;
  f.type = Type::kPing;
  f.t_us = t_us;
  f.sensor = sensor;
  f.echo_us = echo_us;
  return f;
}

// re-seals a frame whose bytes a test changed, so only the changed value is wrong
void reseal(std::vector<uint8_t>& frame) {
  frame.back() = crc8(frame.data() + 1, static_cast<uint8_t>(frame.size() - 2));
}

TEST(Telemetry, Crc8HasTheStandardCheckValue) {
  // CRC-8 with this polynomial and initial value gives 0xF4 over "123456789"
  const std::vector<uint8_t> digits = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(crc8(digits.data(), 9), 0xF4);
  EXPECT_EQ(reference_crc8(digits), 0xF4);
}

TEST(Telemetry, TableCrcEqualsTheBitSerialDefinition) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<uint8_t> bytes(rng() % 20);
    for (auto& b : bytes) b = static_cast<uint8_t>(rng());
    ASSERT_EQ(crc8(bytes.data(), static_cast<uint8_t>(bytes.size())), reference_crc8(bytes));
  }
}

TEST(Telemetry, EveryFrameTypeSurvivesARoundTrip) {
  std::vector<Frame> frames;
  Frame hello;
  hello.type = Type::kHello;
  hello.protocol_version = kProtocolVersion;
  hello.num_algorithms = kNumAlgorithms;
  hello.config_timeout_ms = kConfigTimeoutMs;
  frames.push_back(hello);
  Frame config;
  config.type = Type::kConfig;
  config.config.algorithm = AlgorithmId::kBaseFirst;
  config.config.params = default_values(kPaperParams);
  config.config.params.value[id(PaperParam::kSafeDistanceMm)] = 1234;
  config.config.params.value[id(PaperParam::kArmHoldMs)] = 321;
  config.config.params.value[id(PaperParam::kBaseHoldMs)] = 60000;
  config.config.params.value[id(PaperParam::kArmMapping)] = 1;
  frames.push_back(config);
  Frame ack = config;
  ack.type = Type::kConfigAck;
  ack.config_from_host = true;
  frames.push_back(ack);
  frames.push_back(ping_frame(0xDEADBEEF, 5, 2917));
  frames.push_back(ping_frame(17, 0, kEchoNone));
  Frame wheels;
  wheels.type = Type::kWheels;
  wheels.t_us = 99;
  wheels.drive[0] = -100;
  wheels.drive[1] = 0;
  wheels.drive[2] = 100;
  frames.push_back(wheels);
  Frame arm;
  arm.type = Type::kArm;
  arm.t_us = 1u << 31;
  arm.arm = {117, 52};
  frames.push_back(arm);
  Frame state;
  state.type = Type::kState;
  state.t_us = 5;
  state.phase = Phase::kBaseHold;
  state.sensor = 3;
  frames.push_back(state);
  Frame dropped;
  dropped.type = Type::kDropped;
  dropped.dropped = 513;
  frames.push_back(dropped);
  Frame loop;
  loop.type = Type::kLoop;
  loop.t_us = 123456789;
  frames.push_back(loop);

  Decoder d;
  std::vector<uint8_t> stream;
  for (const Frame& f : frames) {
    const auto bytes = encoded(f);
    ASSERT_FALSE(bytes.empty());
    ASSERT_LE(bytes.size(), kMaxFrame);
    stream.insert(stream.end(), bytes.begin(), bytes.end());
  }
  const auto got = decode_all(d, stream);
  ASSERT_EQ(got.size(), frames.size());
  EXPECT_EQ(d.rejected(), 0u);
  EXPECT_EQ(d.skipped(), 0u);
  for (size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(got[i].type, frames[i].type) << i;
  EXPECT_EQ(got[0].config_timeout_ms, kConfigTimeoutMs);
  EXPECT_EQ(got[1].config.algorithm, AlgorithmId::kBaseFirst);
  EXPECT_EQ(got[1].config.params.count, 4);
  EXPECT_EQ(got[1].config.params.value[id(PaperParam::kSafeDistanceMm)], 1234);
  EXPECT_EQ(got[1].config.params.value[id(PaperParam::kArmHoldMs)], 321);
  EXPECT_EQ(got[1].config.params.value[id(PaperParam::kBaseHoldMs)], 60000);
  EXPECT_EQ(got[1].config.params.value[id(PaperParam::kArmMapping)], 1);
  EXPECT_TRUE(got[1].config == config.config);
  EXPECT_TRUE(got[2].config == config.config);
  EXPECT_TRUE(got[2].config_from_host);
  EXPECT_EQ(got[3].t_us, 0xDEADBEEFu);
  EXPECT_EQ(got[3].sensor, 5);
  EXPECT_EQ(got[3].echo_us, 2917);
  EXPECT_EQ(got[4].echo_us, kEchoNone);
  EXPECT_EQ(got[5].drive[0], -100);
  EXPECT_EQ(got[5].drive[2], 100);
  EXPECT_EQ(got[6].t_us, 1u << 31);
  EXPECT_EQ(got[6].arm.servo1_deg, 117);
  EXPECT_EQ(got[6].arm.servo2_deg, 52);
  EXPECT_EQ(got[7].phase, Phase::kBaseHold);
  EXPECT_EQ(got[7].sensor, 3);
  EXPECT_EQ(got[8].dropped, 513);
  EXPECT_EQ(got[9].t_us, 123456789u);
}

TEST(Telemetry, AFrameWithABadChecksumIsDroppedAndTheNextOneDecoded) {
  auto bad = encoded(ping_frame(1, 2, 300));
  bad[5] ^= 0x10;  // one bit of the time field
  const auto good = encoded(ping_frame(2, 3, 400));
  std::vector<uint8_t> stream = bad;
  stream.insert(stream.end(), good.begin(), good.end());
  Decoder d;
  const auto got = decode_all(d, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].t_us, 2u);
  EXPECT_GE(d.rejected(), 1u);
}

TEST(Telemetry, ATruncatedFrameDoesNotSwallowTheFrameAfterIt) {
  // the first frame loses its tail on the wire; its length field then spans the start of
  // the second frame, whose SYNC the decoder must find again
  auto cut = encoded(ping_frame(1, 1, 500));
  cut.resize(4);
  const auto good = encoded(ping_frame(9, 4, 600));
  std::vector<uint8_t> stream = cut;
  stream.insert(stream.end(), good.begin(), good.end());
  Decoder d;
  const auto got = decode_all(d, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].t_us, 9u);
  EXPECT_EQ(got[0].sensor, 4);
}

TEST(Telemetry, LineNoiseBeforeAFrameIsSkipped) {
  std::vector<uint8_t> stream = {0x00, 0xFF, 0x13, 0x37};
  const auto good = encoded(ping_frame(3, 0, 700));
  stream.insert(stream.end(), good.begin(), good.end());
  Decoder d;
  const auto got = decode_all(d, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(d.skipped(), 4u);
}

TEST(Telemetry, ALengthAboveTheLargestPayloadIsRejectedAtOnce) {
  // SYNC then an impossible length: the decoder must not wait for 200 more bytes
  std::vector<uint8_t> stream = {kSync, 200};
  const auto good = encoded(ping_frame(4, 1, 800));
  stream.insert(stream.end(), good.begin(), good.end());
  Decoder d;
  const auto got = decode_all(d, stream);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].t_us, 4u);
  EXPECT_EQ(d.rejected(), 1u);
}

TEST(Telemetry, WellSealedFramesWithImpossibleValuesAreRejected) {
  std::vector<std::vector<uint8_t>> bad;
  auto sensor = encoded(ping_frame(1, 0, 100));
  sensor[7] = kNumSensors;  // sensor 7 of 6
  bad.push_back(sensor);
  auto echo = encoded(ping_frame(1, 0, 100));
  echo[8] = 0x80;  // echo 0x8064 us: above the no-echo threshold yet not kEchoNone
  echo[9] = 0x80;
  bad.push_back(echo);
  Frame wheels;
  wheels.type = Type::kWheels;
  auto drive = encoded(wheels);
  drive[7] = 101;  // more than full drive
  bad.push_back(drive);
  auto type = encoded(ping_frame(1, 0, 100));
  type[2] = 0x42;  // no such type
  bad.push_back(type);
  auto length = encoded(ping_frame(1, 0, 100));
  length[2] = static_cast<uint8_t>(Type::kLoop);  // a Loop frame has 4 bytes, not 7
  bad.push_back(length);
  Frame config;
  config.type = Type::kConfig;
  config.config = default_config();
  auto algorithm = encoded(config);
  algorithm[3] = kNumAlgorithms;  // no such algorithm
  bad.push_back(algorithm);
  auto distance = encoded(config);
  distance[6] = 0;  // pair 0 (safe_distance_mm) = 0 mm, below its 20 mm
  distance[7] = 0;
  bad.push_back(distance);
  for (size_t i = 0; i < bad.size(); ++i) {
    reseal(bad[i]);
    Decoder d;
    EXPECT_TRUE(decode_all(d, bad[i]).empty()) << "case " << i;
    EXPECT_GE(d.rejected(), 1u) << "case " << i;
  }
}

TEST(Telemetry, ConfigValidation) {
  Config c = default_config();
  EXPECT_TRUE(valid_config(c));
  EXPECT_EQ(c.algorithm, AlgorithmId::kArmFirst);
  EXPECT_EQ(c.params.count, 4);
  EXPECT_EQ(c.params.value[id(PaperParam::kSafeDistanceMm)], 500);
  c.params.value[id(PaperParam::kSafeDistanceMm)] = 4001;  // the table's max is 4000
  EXPECT_FALSE(valid_config(c));
  c.params.value[id(PaperParam::kSafeDistanceMm)] = 4000;
  EXPECT_TRUE(valid_config(c));
  c.params.value[id(PaperParam::kArmMapping)] = 2;  // geometric or paper only
  EXPECT_FALSE(valid_config(c));
  c = default_config();
  c.params.count = 3;  // every declared parameter, no fewer
  EXPECT_FALSE(valid_config(c));
  c = default_config();
  c.algorithm = static_cast<AlgorithmId>(kNumAlgorithms);
  EXPECT_FALSE(valid_config(c));
}

// The Config frame of protocol 2, byte by byte (docs/fil.md): algorithm, pair count, then
// (id u8, value int32 little-endian) pairs; ids left out keep their defaults.
TEST(Telemetry, ConfigFrameCarriesIdValuePairs) {
  Frame f;
  f.type = Type::kConfig;
  f.config = default_config();
  f.config.algorithm = AlgorithmId::kBaseFirst;
  f.config.params.value[id(PaperParam::kSafeDistanceMm)] = 600;  // 0x0258
  const auto bytes = encoded(f);
  ASSERT_EQ(bytes.size(), 4u + 2u + 4u * 5u);
  EXPECT_EQ(bytes[1], 22);    // LEN
  EXPECT_EQ(bytes[2], 0x81);  // TYPE
  EXPECT_EQ(bytes[3], 1);     // base-first
  EXPECT_EQ(bytes[4], 4);     // four pairs
  EXPECT_EQ(bytes[5], 0);     // id 0: safe_distance_mm
  EXPECT_EQ(bytes[6], 0x58);
  EXPECT_EQ(bytes[7], 0x02);
  EXPECT_EQ(bytes[8], 0);
  EXPECT_EQ(bytes[9], 0);

  // a host may send only some pairs: here just id 2 (base_hold_ms) = 300
  const uint8_t payload[] = {0, 1, 2, 0x2C, 0x01, 0, 0};
  Frame got;
  ASSERT_TRUE(parse_payload(Type::kConfig, payload, sizeof payload, &got));
  EXPECT_EQ(got.config.params.count, 4);
  EXPECT_EQ(got.config.params.value[id(PaperParam::kBaseHoldMs)], 300);
  EXPECT_EQ(got.config.params.value[id(PaperParam::kSafeDistanceMm)], 500);  // default

  // an unknown id, a repeated id, a value out of range, a wrong length: rejected
  const uint8_t unknown_id[] = {0, 1, 4, 0, 0, 0, 0};
  const uint8_t repeated[] = {0, 2, 1, 1, 0, 0, 0, 1, 2, 0, 0, 0};
  const uint8_t too_far[] = {0, 1, 0, 0xA1, 0x0F, 0, 0};  // 4001 mm
  const uint8_t short_pair[] = {0, 1, 0, 0xF4, 0x01, 0};
  EXPECT_FALSE(parse_payload(Type::kConfig, unknown_id, sizeof unknown_id, &got));
  EXPECT_FALSE(parse_payload(Type::kConfig, repeated, sizeof repeated, &got));
  EXPECT_FALSE(parse_payload(Type::kConfig, too_far, sizeof too_far, &got));
  EXPECT_FALSE(parse_payload(Type::kConfig, short_pair, sizeof short_pair, &got));
  // a protocol-1 Config (algorithm, three u16, mapping) reads as a bad pair count
  const uint8_t v1[] = {0, 0xF4, 0x01, 0xC8, 0x00, 0xF4, 0x01, 0};
  EXPECT_FALSE(parse_payload(Type::kConfig, v1, sizeof v1, &got));
}

TEST(Telemetry, EchoFieldMarksNoEchoAndKeepsRealEchoes) {
  EXPECT_EQ(echo_field(0), kEchoNone);
  EXPECT_EQ(echo_field(1), 1);
  EXPECT_EQ(echo_field(kNoEchoThresholdUs - 1), kNoEchoThresholdUs - 1);
  EXPECT_EQ(echo_field(kNoEchoThresholdUs), kEchoNone);
  EXPECT_EQ(echo_field(38000), kEchoNone);
}

}  // namespace
}  // namespace hribench::controller::telemetry
