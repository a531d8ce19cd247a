// The serial protocol between the robot's firmware and a host: telemetry frames from the
// robot, the start-up configuration command to it. Both sides use this one encoder and
// decoder, so they agree by construction (docs/fil.md, "Telemetry").
//
// Frame: SYNC (0xA5), LEN (payload bytes, 0..kMaxPayload), TYPE, PAYLOAD, CRC.
// CRC is CRC-8 (polynomial 0x07, initial 0x00) over LEN, TYPE and PAYLOAD.
// Multi-byte fields are little-endian. Times are the firmware's now_us().
#ifndef HRIBENCH_CONTROLLER_TELEMETRY_H_
#define HRIBENCH_CONTROLLER_TELEMETRY_H_

#include <stdint.h>

#include "hribench/controller/algorithm.h"
#include "hribench/controller/algorithms.h"
#include "hribench/controller/board.h"
#include "hribench/controller/platform.h"

namespace hribench {
namespace controller {
namespace telemetry {

/// Protocol version carried in the Hello frame; bump on any incompatible change.
/// 2: the Config and ConfigAck frames carry (id, value) pairs of the algorithm's declared
/// parameters instead of three fixed fields, and Hello carries the reset cause (MCUSR).
/// 3: up to ten pairs (kMaxParams; protocol 2 took eight), and ssm's ninth parameter,
/// deadband_pct.
constexpr uint8_t kProtocolVersion = 3;
/// First byte of every frame.
constexpr uint8_t kSync = 0xA5;
/// Bytes of one (id, value) pair in a Config or ConfigAck frame: id u8, value int32.
constexpr uint8_t kParamPairBytes = 5;
/// Largest payload of any frame type, bytes: a ConfigAck with kMaxParams pairs.
constexpr uint8_t kMaxPayload = 3 + kParamPairBytes * kMaxParams;
/// SYNC + LEN + TYPE + CRC.
constexpr uint8_t kOverhead = 4;
/// Largest frame on the wire, bytes.
constexpr uint8_t kMaxFrame = kMaxPayload + kOverhead;
/// Serial line speed of UART0, baud (8N1).
constexpr uint32_t kBaud = 115200;
/// How long the firmware waits at start-up for a Config frame before using the defaults, ms.
constexpr uint16_t kConfigTimeoutMs = 1000;
/// Reset cause bits of the Hello frame: the ATmega2560's MCUSR flags, as the firmware read
/// them before clearing them. Several can be set (a power-on reset leaves its flag until
/// cleared, and the firmware clears them at every start).
constexpr uint8_t kResetPowerOn = 1u << 0;   ///< PORF: power came up.
constexpr uint8_t kResetExternal = 1u << 1;  ///< EXTRF: the RESET pin (a host opening the port).
constexpr uint8_t kResetBrownOut = 1u << 2;  ///< BORF: the supply dipped below the BOD level.
constexpr uint8_t kResetWatchdog = 1u << 3;  ///< WDRF: the watchdog timed out (a hung loop).
constexpr uint8_t kResetJtag = 1u << 4;      ///< JTRF: a JTAG reset.

/// The name of the reset a Hello's reset_cause reports: "watchdog", "brown-out",
/// "external", "power-on", "jtag" (in that order of precedence, as a later cause is the
/// one that reset the part), or "none" when no flag is set.
const char* reset_cause_name(uint8_t reset_cause);

/// Echo value in a Ping frame meaning "no echo" (the line never rose, or it stayed high
/// for at least kNoEchoThresholdUs).
constexpr uint16_t kEchoNone = 0xFFFF;

/// Frame types. Robot-to-host types are below 0x80, host-to-robot ones above.
enum class Type : uint8_t {
  kHello = 0x01,      ///< Boot: protocol version, algorithm count, config timeout, reset cause.
  kConfigAck = 0x02,  ///< The configuration in force and where it came from.
  kStart = 0x03,      ///< The algorithm's begin() is called now.
  kPing = 0x04,       ///< One ping: sensor and echo time.
  kWheels = 0x05,     ///< A set_wheels call.
  kArm = 0x06,        ///< A set_arm call.
  kState = 0x07,      ///< A report_state call.
  kDropped = 0x08,    ///< Frames dropped since the last one because the TX buffer was full.
  kLoop = 0x09,       ///< A pass of the algorithm's loop() ended.
  kConfig = 0x81,     ///< Host to robot: the start-up configuration.
};

/// The start-up configuration: which algorithm, with which parameters. A decoded Config
/// holds every parameter of the algorithm (the pairs of the frame applied over the
/// defaults); default_config() is arm-first at its defaults.
struct Config {
  AlgorithmId algorithm = AlgorithmId::kArmFirst;  ///< Default: Algorithm 1.
  ParamValues params;                              ///< By id of algorithm_params(algorithm).
};

/// Arm-first with every parameter at its default: what the firmware runs without a Config.
inline Config default_config() {
  Config c;
  c.algorithm = AlgorithmId::kArmFirst;
  c.params = algorithm_defaults(c.algorithm);
  return c;
}

/// Same algorithm and parameters.
inline bool operator==(const Config& a, const Config& b) {
  return a.algorithm == b.algorithm && a.params == b.params;
}
/// Not operator==.
inline bool operator!=(const Config& a, const Config& b) {
  return !(a == b);
}

/// One decoded frame. Only the fields of `type` are meaningful.
struct Frame {
  Type type = Type::kHello;
  uint32_t t_us = 0;  ///< kStart, kPing, kWheels, kArm, kState, kLoop.
  // kHello
  uint8_t protocol_version = 0;
  uint8_t num_algorithms = 0;
  uint16_t config_timeout_ms = 0;
  uint8_t reset_cause = 0;  ///< kHello: the AVR's MCUSR at reset (kResetPowerOn, ...).
  // kConfig, kConfigAck
  Config config;
  bool config_from_host = false;  ///< kConfigAck: true when a Config frame was applied.
  // kPing, kState
  uint8_t sensor = 0;            ///< 0-based; kState: kNumSensors when none.
  uint16_t echo_us = kEchoNone;  ///< kPing: echo high time, or kEchoNone.
  // kWheels
  int8_t drive[kNumWheels] = {0, 0, 0};
  // kArm
  ArmPose arm = kArmUpright;
  // kState
  Phase phase = Phase::kIdle;
  // kDropped
  uint16_t dropped = 0;
};

/// Echo time as carried in a Ping frame: kEchoNone for 0 or >= kNoEchoThresholdUs.
inline uint16_t echo_field(uint32_t echo_us) {
  return (echo_us == 0 || echo_us >= kNoEchoThresholdUs) ? kEchoNone
                                                         : static_cast<uint16_t>(echo_us);
}

/// CRC-8, polynomial 0x07, over `n` bytes, continuing from `crc`.
uint8_t crc8(const uint8_t* data, uint8_t n, uint8_t crc = 0);

/// Encodes `frame` into `out` (at least kMaxFrame bytes). Returns the frame length, or 0
/// when the frame holds an invalid value (e.g. an unknown type).
uint8_t encode(const Frame& frame, uint8_t* out);

/// Validates a configuration: a known algorithm and every one of its declared parameters
/// within its range. Both ends call it; the firmware falls back to default_config() when
/// it fails.
bool valid_config(const Config& config);

/// Byte-at-a-time frame decoder with resynchronisation. Feed it bytes; it returns a frame
/// each time one completes with a good checksum and a well-formed payload. A bad length,
/// checksum or payload drops the frame and resumes the search for SYNC at the byte after
/// the bad frame's SYNC, so a SYNC value inside a corrupted frame is not lost.
class Decoder {
 public:
  /// Consumes one byte; true when `out` now holds a complete, valid frame.
  bool feed(uint8_t byte, Frame* out);
  /// Forgets a partial frame.
  void reset() { n_ = 0; }

  /// Frames decoded so far.
  uint32_t frames() const { return frames_; }
  /// Frames rejected so far (bad length, checksum, type or payload).
  uint32_t rejected() const { return rejected_; }
  /// Bytes skipped while looking for SYNC.
  uint32_t skipped() const { return skipped_; }

 private:
  /// Runs the state machine over buf_[0..n_); returns true with a frame in `out`.
  bool scan(Frame* out);

  uint8_t buf_[kMaxFrame];
  uint8_t n_ = 0;
  uint32_t frames_ = 0, rejected_ = 0, skipped_ = 0;
};

/// Parses a payload of type `type` (as found between TYPE and CRC) into `out`. False when
/// the length or a value is wrong for the type. Exposed for tests and for recorders.
bool parse_payload(Type type, const uint8_t* payload, uint8_t len, Frame* out);

}  // namespace telemetry
}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_TELEMETRY_H_
