// Telemetry frames out of a byte stream that arrives in pieces: the controller library's
// decoder (controller/telemetry.h) fed chunk by chunk, with the counts a recording reports
// (frames rejected, bytes skipped, frames the firmware dropped, gaps in its clock).
#ifndef HRIBENCH_LAB_FRAME_STREAM_H_
#define HRIBENCH_LAB_FRAME_STREAM_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hribench/controller/telemetry.h"

namespace hribench::lab {

/// Whether frames of `type` carry the firmware's clock (Frame::t_us).
bool has_time(controller::telemetry::Type type);

/// Longest silence of the firmware's clock between two consecutive timed frames that is not
/// a gap, µs. The longest wait of the paper's algorithms is base_hold (0.5 s by default) and
/// each pass of their loop sends frames, so 1 s without one means frames were lost.
constexpr uint32_t kTimeGapUs = 1000000;

/// What the stream has seen so far.
struct StreamCounts {
  uint32_t frames = 0;          ///< Valid frames decoded.
  uint32_t bad_frames = 0;      ///< Frames rejected (bad length, checksum, type or payload).
  uint32_t skipped_bytes = 0;   ///< Bytes skipped while looking for a frame's start.
  uint32_t dropped_frames = 0;  ///< Sum of the firmware's Dropped frames (its TX buffer full).
  /// Consecutive timed frames more than kTimeGapUs apart, or going back in time.
  uint32_t time_gaps = 0;
};

/// An incremental decoder: bytes in, in any pieces (a frame may be split across reads,
/// garbage may sit between frames), frames out in order.
class FrameStream {
 public:
  /// Decodes `n` bytes, appending every completed frame to `out`.
  void feed(const uint8_t* data, size_t n, std::vector<controller::telemetry::Frame>* out);
  /// The counts so far.
  StreamCounts counts() const;

 private:
  controller::telemetry::Decoder decoder_;
  uint32_t dropped_ = 0, gaps_ = 0;
  bool timed_ = false;  // a timed frame has been seen
  uint32_t last_t_us_ = 0;
};

}  // namespace hribench::lab

#endif  // HRIBENCH_LAB_FRAME_STREAM_H_
