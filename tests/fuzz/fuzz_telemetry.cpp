// Fuzz target: the telemetry decoder. The first byte chooses the mode: even, the rest is
// fed to a Decoder as raw bytes (line noise); odd, the rest builds valid frames (a type
// and field bytes per frame, encoded with telemetry::encode) and then flips the bits the
// input names, so the decoder sees frames mutated from valid ones. Every frame decoded
// must encode again to a frame that decodes to the same bytes; the counters must add up.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "hribench/controller/telemetry.h"

namespace tm = hribench::controller::telemetry;

namespace {

/// The frame types, for picking one from a byte.
constexpr tm::Type kTypes[] = {
    tm::Type::kHello, tm::Type::kConfigAck, tm::Type::kStart,   tm::Type::kPing, tm::Type::kWheels,
    tm::Type::kArm,   tm::Type::kState,     tm::Type::kDropped, tm::Type::kLoop, tm::Type::kConfig};

/// Reads the input byte by byte; past the end it gives zeros.
struct Bytes {
  const uint8_t* p;
  size_t n;
  size_t i = 0;
  bool more() const { return i < n; }
  uint8_t next() { return i < n ? p[i++] : 0; }
};

/// A frame of type `type` with fields taken from `in` (parse_payload checks them when the
/// stream is decoded, so an out-of-range field is one more kind of bad frame).
std::vector<uint8_t> frame_from(Bytes& in) {
  uint8_t payload[tm::kMaxPayload];
  const tm::Type type = kTypes[in.next() % (sizeof kTypes / sizeof kTypes[0])];
  tm::Frame f;
  f.type = type;
  for (uint8_t& b : payload) b = in.next();
  // a payload of valid bytes parsed as the type, else the default frame of the type
  tm::Frame parsed;
  for (uint8_t len = 0; len <= tm::kMaxPayload; ++len) {
    if (tm::parse_payload(type, payload, len, &parsed)) {
      f = parsed;
      break;
    }
  }
  uint8_t out[tm::kMaxFrame];
  const uint8_t n = tm::encode(f, out);
  return std::vector<uint8_t>(out, out + n);
}

/// Decodes `stream`; every frame decoded must survive encode and decode unchanged.
void decode_all(const std::vector<uint8_t>& stream) {
  tm::Decoder d;
  tm::Frame f;
  for (const uint8_t b : stream) {
    if (!d.feed(b, &f)) continue;
    uint8_t out[tm::kMaxFrame];
    const uint8_t n = tm::encode(f, out);
    if (n == 0) std::abort();  // a decoded frame must be encodable
    tm::Decoder again;
    tm::Frame g;
    bool got = false;
    for (uint8_t i = 0; i < n; ++i) got = again.feed(out[i], &g);
    uint8_t out2[tm::kMaxFrame];
    if (!got || tm::encode(g, out2) != n || std::memcmp(out, out2, n) != 0) std::abort();
  }
  if (d.skipped() > stream.size()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  Bytes in{data + 1, size - 1};
  std::vector<uint8_t> stream;
  if (data[0] % 2 == 0) {
    stream.assign(data + 1, data + size);
  } else {
    const uint8_t frames = static_cast<uint8_t>(1 + in.next() % 8);
    for (uint8_t k = 0; k < frames; ++k) {
      const std::vector<uint8_t> f = frame_from(in);
      stream.insert(stream.end(), f.begin(), f.end());
    }
    // the rest: pairs (position, bit mask) XORed into the stream
    while (in.more() && !stream.empty()) {
      const size_t at = in.next() % stream.size();
      stream[at] = static_cast<uint8_t>(stream[at] ^ in.next());
    }
  }
  decode_all(stream);
  return 0;
}
