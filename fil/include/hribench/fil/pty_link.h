// UART0 of the simulated Mega as a pseudo-terminal (hribench fil --pty), so a program that
// talks to the real robot's serial port (hribench record) can talk to the firmware in the
// loop unchanged. Like the real board, the AVR comes out of reset when the port is opened
// (its Hello follows the open), the firmware's 1 s config window runs at real time and takes
// the Config the program sends; once the run LED is lit the simulation runs as fast as it
// can, the pty's buffer holding it to the reader's pace.
#ifndef HRIBENCH_FIL_PTY_LINK_H_
#define HRIBENCH_FIL_PTY_LINK_H_

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hribench/controller/telemetry.h"

namespace hribench::fil {

/// The host's end of UART0 on a pseudo-terminal. POSIX (posix_openpt); not copyable.
class PtyLink {
 public:
  /// Creates the pseudo-terminal, raw at 115200 8N1. Throws FilError when the system has
  /// none to give.
  PtyLink();
  ~PtyLink();
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;

  /// The path a program opens (e.g. /dev/pts/3).
  const std::string& path() const { return path_; }

  /// Waits until a program opens path(), at most `timeout_s`; false when none did.
  bool wait_for_open(double timeout_s);

  /// A byte the firmware transmitted; buffered until the next exchange().
  void send(uint8_t byte) { out_.push_back(byte); }

  /// Writes the buffered bytes to the program (waiting while the pty is full, dropping them
  /// once the program has closed it) and returns the bytes it wrote since the last call.
  /// With `pace`, first sleeps until as much wall time has passed since the open as `avr_s`
  /// (the AVR's time since reset, s), so the firmware's timeouts last what they do on the
  /// board.
  std::vector<uint8_t> exchange(double avr_s, bool pace);

  /// The run is over: from now on the link waits at most kLingerS for the program to close
  /// the port (the board would keep running), then reports host_closed().
  void end_of_run();
  /// The program closed the port after opening it, or the linger after end_of_run passed.
  bool host_closed() const { return closed_; }

  /// The Config the program sent, decoded from the bytes it wrote; nullopt before it sent one.
  const std::optional<controller::telemetry::Config>& host_config() const { return config_; }
  /// Whether a ConfigAck reports what the program asked for: its Config from the host, or
  /// the defaults when it sent none.
  bool acknowledges(const controller::telemetry::Frame& ack) const;

  /// Longest wait after the run for the program to close the port, s.
  static constexpr double kLingerS = 10.0;

 private:
  void flush();

  int master_ = -1;
  std::string path_;
  std::vector<uint8_t> out_;
  bool closed_ = false;
  std::chrono::steady_clock::time_point opened_at_{}, ended_at_{};
  bool ended_ = false;
  controller::telemetry::Decoder host_decoder_;
  std::optional<controller::telemetry::Config> config_;
};

}  // namespace hribench::fil

#endif  // HRIBENCH_FIL_PTY_LINK_H_
