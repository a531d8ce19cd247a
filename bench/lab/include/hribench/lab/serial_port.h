// The robot's serial port: a tty opened raw at 115200 8N1 with termios, read with a
// timeout, written whole, and noticed when it vanishes (a USB cable pulled: EIO or a
// hang-up). POSIX only; no library beyond the C one.
#ifndef HRIBENCH_LAB_SERIAL_PORT_H_
#define HRIBENCH_LAB_SERIAL_PORT_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include "hribench/core/input_error.h"

namespace hribench::lab {

/// A port that cannot be used: missing, busy, not a tty, no permission. Bad input to the
/// bench (exit status 2), reported as the message alone (it names the port).
class SerialError : public core::InputError {
 public:
  explicit SerialError(const std::string& message) : core::InputError("", 0, 0, message) {}
};

/// What one read gave.
enum class ReadStatus {
  kData,      ///< At least one byte.
  kTimeout,   ///< Nothing within the timeout.
  kVanished,  ///< The port is gone (EIO, hang-up, the other end closed); no more bytes.
};

/// An open serial port, raw 8N1 at kBaud, no flow control, closed when destroyed.
class SerialPort {
 public:
  /// Opens `path` (e.g. /dev/ttyACM0) and sets it raw at 115200 8N1, discarding bytes
  /// already waiting. Takes an exclusive lock (flock and TIOCEXCL), so a second recorder or
  /// an uploader cannot share it. Throws SerialError for a missing port, a busy one, one
  /// that is not a tty or one the user may not open.
  explicit SerialPort(const std::string& path);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Reads up to `size` bytes into `out`, waiting at most `timeout_ms` for the first one.
  /// `*n` is the count read (0 unless kData). Interrupted waits (a signal) return kTimeout,
  /// so the caller can look at its stop flag.
  ReadStatus read(uint8_t* out, size_t size, int timeout_ms, size_t* n);

  /// Writes all of `data`; false when the port has vanished.
  bool write(const uint8_t* data, size_t size);

  /// The path it was opened with.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace hribench::lab

#endif  // HRIBENCH_LAB_SERIAL_PORT_H_
