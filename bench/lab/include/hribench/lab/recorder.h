// Recording the robot live: open its port (which resets a Mega), wait for its Hello, send
// the start-up Config, and keep every byte until the robot's clock reaches the duration,
// the user interrupts, the robot resets or the port vanishes.
#ifndef HRIBENCH_LAB_RECORDER_H_
#define HRIBENCH_LAB_RECORDER_H_

#include <csignal>
#include <functional>
#include <stdexcept>
#include <string>

#include "hribench/controller/telemetry.h"
#include "hribench/lab/recording.h"

namespace hribench::lab {

/// The robot did not answer as the firmware does (no Hello, no Start, the port gone before
/// the run began): nothing was recorded. Exit status 1.
class RecorderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How to record.
struct RecordOptions {
  std::string port;                      ///< e.g. /dev/ttyACM0.
  controller::telemetry::Config config;  ///< Sent in answer to Hello.
  double duration_s = 0.0;               ///< Stop when the robot's clock is this far past Start, s.
  /// Longest wait for Hello after opening the port, s. A Mega resets when its port opens
  /// and its bootloader waits about 1 s before the firmware starts.
  double hello_timeout_s = 5.0;
  /// Set (by a SIGINT handler) to end the recording; may be null.
  const volatile std::sig_atomic_t* interrupted = nullptr;
  /// Told each step of the handshake, for the user; may be empty.
  std::function<void(const std::string&)> progress;
};

/// What was received.
struct RawRecording {
  std::string bytes;  ///< Every byte received, from the open on (serial.bin).
  StopReason stop = StopReason::kDuration;
};

/// Records one run. Throws SerialError when the port cannot be opened and RecorderError
/// when no Hello comes within hello_timeout_s, the firmware speaks another protocol, no
/// Start follows the Config, or the port vanishes or the user interrupts before Start.
/// After Start every ending keeps the bytes.
RawRecording record_port(const RecordOptions& options);

}  // namespace hribench::lab

#endif  // HRIBENCH_LAB_RECORDER_H_
