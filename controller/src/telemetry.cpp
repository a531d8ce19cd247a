#include "hribench/controller/telemetry.h"

namespace hribench {
namespace controller {
namespace telemetry {
namespace {

// little-endian writer and reader over a byte buffer

struct Writer {
  uint8_t* p;
  uint8_t n;
  void u8(uint8_t v) { p[n++] = v; }
  void u16(uint16_t v) {
    u8(static_cast<uint8_t>(v & 0xFF));
    u8(static_cast<uint8_t>(v >> 8));
  }
  void u32(uint32_t v) {
    u16(static_cast<uint16_t>(v & 0xFFFF));
    u16(static_cast<uint16_t>(v >> 16));
  }
};

struct Reader {
  const uint8_t* p;
  uint8_t n;
  uint8_t u8() { return p[n++]; }
  uint16_t u16() {
    const uint16_t lo = u8();
    return static_cast<uint16_t>(lo | (static_cast<uint16_t>(u8()) << 8));
  }
  uint32_t u32() {
    const uint32_t lo = u16();
    return lo | (static_cast<uint32_t>(u16()) << 16);
  }
};

// payload length of each fixed-length type; 0xFF for an unknown type, 0 for the Config
// frames, whose length follows from their pair count (config_length)
uint8_t payload_length(Type type) {
  switch (type) {
    case Type::kHello:
      return 5;
    case Type::kStart:
      return 4;
    case Type::kPing:
      return 7;
    case Type::kWheels:
      return 7;
    case Type::kArm:
      return 6;
    case Type::kState:
      return 6;
    case Type::kDropped:
      return 2;
    case Type::kLoop:
      return 4;
    case Type::kConfig:
    case Type::kConfigAck:
      return 0;
  }
  return 0xFF;
}

// Config: algorithm u8, pair count u8, pairs; ConfigAck adds from_host u8
uint8_t config_length(Type type, uint8_t pairs) {
  return static_cast<uint8_t>(2 + kParamPairBytes * pairs + (type == Type::kConfigAck ? 1 : 0));
}

bool is_config(Type type) {
  return type == Type::kConfig || type == Type::kConfigAck;
}

// every parameter, as pairs with ids 0..count-1
void write_config(Writer& w, const Config& c) {
  w.u8(static_cast<uint8_t>(c.algorithm));
  w.u8(c.params.count);
  for (uint8_t i = 0; i < c.params.count; ++i) {
    w.u8(i);
    w.u32(static_cast<uint32_t>(c.params.value[i]));
  }
}

// the pairs applied over the algorithm's defaults; false for an unknown algorithm, an
// unknown or repeated id, or a value out of its range
bool read_config(Reader& r, Config* out) {
  const uint8_t algorithm = r.u8();
  const uint8_t pairs = r.u8();
  if (algorithm >= kNumAlgorithms) return false;
  Config c;
  c.algorithm = static_cast<AlgorithmId>(algorithm);
  const ParamTable table = algorithm_params(c.algorithm);
  c.params = default_values(table);
  static_assert(kMaxParams <= 16, "seen holds one bit per parameter id");
  uint16_t seen = 0;  // bit i: id i was given
  for (uint8_t k = 0; k < pairs; ++k) {
    const uint8_t id = r.u8();
    const int32_t value = static_cast<int32_t>(r.u32());
    if (id >= table.count || (seen & (1u << id)) != 0) return false;
    if (!param_in_range(table, id, value)) return false;
    seen = static_cast<uint16_t>(seen | (1u << id));
    c.params.value[id] = value;
  }
  *out = c;
  return true;
}

bool valid_drive(int8_t d) {
  return d >= -kFullDrive && d <= kFullDrive;
}

void shift(uint8_t* buf, uint8_t* n, uint8_t by) {
  for (uint8_t i = by; i < *n; ++i) buf[i - by] = buf[i];
  *n = static_cast<uint8_t>(*n - by);
}

}  // namespace

uint8_t crc8(const uint8_t* data, uint8_t n, uint8_t crc) {
  // four bits at a time through a 16-entry table: kCrcNibble[i] is the CRC register after
  // shifting i << 4 through four steps of the polynomial. A quarter of the bit-serial loop's
  // cost on the AVR, for 16 bytes of RAM (tests check it against the bit-serial definition)
  static const uint8_t kCrcNibble[16] = {0x00, 0x07, 0x0E, 0x09, 0x1C, 0x1B, 0x12, 0x15,
                                         0x38, 0x3F, 0x36, 0x31, 0x24, 0x23, 0x2A, 0x2D};
  for (uint8_t i = 0; i < n; ++i) {
    crc = static_cast<uint8_t>(crc ^ data[i]);
    crc = static_cast<uint8_t>((crc << 4) ^ kCrcNibble[crc >> 4]);
    crc = static_cast<uint8_t>((crc << 4) ^ kCrcNibble[crc >> 4]);
  }
  return crc;
}

const char* reset_cause_name(uint8_t reset_cause) {
  if (reset_cause & kResetWatchdog) return "watchdog";
  if (reset_cause & kResetBrownOut) return "brown-out";
  if (reset_cause & kResetExternal) return "external";
  if (reset_cause & kResetPowerOn) return "power-on";
  if (reset_cause & kResetJtag) return "jtag";
  return "none";
}

bool valid_config(const Config& c) {
  return static_cast<uint8_t>(c.algorithm) < kNumAlgorithms &&
         valid_values(algorithm_params(c.algorithm), c.params);
}

uint8_t encode(const Frame& f, uint8_t* out) {
  if (is_config(f.type) && f.config.params.count > kMaxParams) return 0;
  const uint8_t len =
      is_config(f.type) ? config_length(f.type, f.config.params.count) : payload_length(f.type);
  if (len > kMaxPayload) return 0;
  Writer w{out, 0};
  w.u8(kSync);
  w.u8(len);
  w.u8(static_cast<uint8_t>(f.type));
  switch (f.type) {
    case Type::kHello:
      w.u8(f.protocol_version);
      w.u8(f.num_algorithms);
      w.u16(f.config_timeout_ms);
      w.u8(f.reset_cause);
      break;
    case Type::kConfigAck:
      write_config(w, f.config);
      w.u8(f.config_from_host ? 1 : 0);
      break;
    case Type::kConfig:
      write_config(w, f.config);
      break;
    case Type::kStart:
    case Type::kLoop:
      w.u32(f.t_us);
      break;
    case Type::kPing:
      w.u32(f.t_us);
      w.u8(f.sensor);
      w.u16(f.echo_us);
      break;
    case Type::kWheels:
      w.u32(f.t_us);
      for (uint8_t i = 0; i < kNumWheels; ++i) w.u8(static_cast<uint8_t>(f.drive[i]));
      break;
    case Type::kArm:
      w.u32(f.t_us);
      w.u8(f.arm.servo1_deg);
      w.u8(f.arm.servo2_deg);
      break;
    case Type::kState:
      w.u32(f.t_us);
      w.u8(static_cast<uint8_t>(f.phase));
      w.u8(f.sensor);
      break;
    case Type::kDropped:
      w.u16(f.dropped);
      break;
  }
  // the CRC covers LEN, TYPE and the payload
  w.u8(crc8(out + 1, static_cast<uint8_t>(w.n - 1)));
  return w.n;
}

bool parse_payload(Type type, const uint8_t* payload, uint8_t len, Frame* out) {
  if (is_config(type)) {
    if (len < 2 || payload[1] > kMaxParams || len != config_length(type, payload[1])) return false;
  } else if (len != payload_length(type)) {
    return false;
  }
  Frame f;
  f.type = type;
  Reader r{payload, 0};
  switch (type) {
    case Type::kHello:
      f.protocol_version = r.u8();
      f.num_algorithms = r.u8();
      f.config_timeout_ms = r.u16();
      f.reset_cause = r.u8();
      break;
    case Type::kConfigAck: {
      if (!read_config(r, &f.config)) return false;
      const uint8_t from_host = r.u8();
      if (from_host > 1) return false;
      f.config_from_host = from_host == 1;
      break;
    }
    case Type::kConfig:
      if (!read_config(r, &f.config)) return false;
      break;
    case Type::kStart:
    case Type::kLoop:
      f.t_us = r.u32();
      break;
    case Type::kPing:
      f.t_us = r.u32();
      f.sensor = r.u8();
      f.echo_us = r.u16();
      if (f.sensor >= kNumSensors) return false;
      if (f.echo_us != kEchoNone && f.echo_us >= kNoEchoThresholdUs) return false;
      break;
    case Type::kWheels:
      f.t_us = r.u32();
      for (uint8_t i = 0; i < kNumWheels; ++i) {
        f.drive[i] = static_cast<int8_t>(r.u8());
        if (!valid_drive(f.drive[i])) return false;
      }
      break;
    case Type::kArm:
      f.t_us = r.u32();
      f.arm.servo1_deg = r.u8();
      f.arm.servo2_deg = r.u8();
      if (f.arm.servo1_deg > 180 || f.arm.servo2_deg > 180) return false;
      break;
    case Type::kState: {
      f.t_us = r.u32();
      const uint8_t phase = r.u8();
      f.sensor = r.u8();
      if (phase > static_cast<uint8_t>(Phase::kBaseHold) || f.sensor > kNumSensors) return false;
      f.phase = static_cast<Phase>(phase);
      break;
    }
    case Type::kDropped:
      f.dropped = r.u16();
      break;
    default:
      return false;
  }
  *out = f;
  return true;
}

bool Decoder::feed(uint8_t byte, Frame* out) {
  buf_[n_++] = byte;
  return scan(out);
}

bool Decoder::scan(Frame* out) {
  for (;;) {
    // drop everything before the next SYNC
    uint8_t i = 0;
    while (i < n_ && buf_[i] != kSync) ++i;
    skipped_ += i;
    shift(buf_, &n_, i);
    if (n_ < 2) return false;

    const uint8_t len = buf_[1];
    if (len > kMaxPayload) {
      ++rejected_;
      shift(buf_, &n_, 1);  // this SYNC was not a frame start: look again after it
      continue;
    }
    const uint8_t total = static_cast<uint8_t>(len + kOverhead);
    if (n_ < total) return false;

    const bool crc_ok = crc8(buf_ + 1, static_cast<uint8_t>(len + 2)) == buf_[total - 1];
    if (crc_ok && parse_payload(static_cast<Type>(buf_[2]), buf_ + 3, len, out)) {
      ++frames_;
      shift(buf_, &n_, total);
      return true;
    }
    ++rejected_;
    shift(buf_, &n_, 1);
  }
}

}  // namespace telemetry
}  // namespace controller
}  // namespace hribench
