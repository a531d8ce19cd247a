#include "hribench/lab/frame_stream.h"

namespace hribench::lab {

namespace tm = controller::telemetry;

bool has_time(tm::Type type) {
  switch (type) {
    case tm::Type::kStart:
    case tm::Type::kPing:
    case tm::Type::kWheels:
    case tm::Type::kArm:
    case tm::Type::kState:
    case tm::Type::kLoop:
      return true;
    default:
      return false;
  }
}

void FrameStream::feed(const uint8_t* data, size_t n, std::vector<tm::Frame>* out) {
  tm::Frame f;
  for (size_t i = 0; i < n; ++i) {
    if (!decoder_.feed(data[i], &f)) continue;
    if (f.type == tm::Type::kDropped) dropped_ += f.dropped;
    if (f.type == tm::Type::kHello) timed_ = false;  // a reset restarts the clock
    if (has_time(f.type)) {
      // the difference wraps with the clock (71 min): a "negative" one is a step back
      const uint32_t dt_us = f.t_us - last_t_us_;
      if (timed_ && (dt_us > kTimeGapUs)) ++gaps_;
      timed_ = true;
      last_t_us_ = f.t_us;
    }
    out->push_back(f);
  }
}

StreamCounts FrameStream::counts() const {
  StreamCounts c;
  c.frames = decoder_.frames();
  c.bad_frames = decoder_.rejected();
  c.skipped_bytes = decoder_.skipped();
  c.dropped_frames = dropped_;
  c.time_gaps = gaps_;
  return c;
}

}  // namespace hribench::lab
