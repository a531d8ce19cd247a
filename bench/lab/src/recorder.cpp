#include "hribench/lab/recorder.h"

#include <chrono>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "hribench/controller/algorithms.h"
#include "hribench/lab/frame_stream.h"
#include "hribench/lab/serial_port.h"

namespace hribench::lab {

namespace tm = controller::telemetry;
using Clock = std::chrono::steady_clock;

namespace {

// a read returns at least this often, so the stop flag is looked at
constexpr int kPollMs = 100;
// from Hello to Start: the firmware's config window and some slack
constexpr double kStartTimeoutS = tm::kConfigTimeoutMs / 1000.0 + 2.0;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

RawRecording record_port(const RecordOptions& options) {
  SerialPort port(options.port);
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  say(fmt::format("{}: opened at 115200 8N1; waiting for the robot's Hello (it resets now)",
                  options.port));

  RawRecording rec;
  FrameStream stream;
  std::vector<tm::Frame> frames;
  const Clock::time_point opened = Clock::now();
  Clock::time_point hello_at{};
  bool hello = false, started = false;
  uint32_t start_us = 0;
  const int64_t duration_us = std::llround(options.duration_s * 1e6);
  uint8_t buf[4096];

  for (;;) {
    if (options.interrupted != nullptr && *options.interrupted != 0) {
      if (!started) throw RecorderError("interrupted before the robot started: nothing recorded");
      rec.stop = StopReason::kInterrupted;
      return rec;
    }
    if (!hello && seconds_since(opened) > options.hello_timeout_s) {
      throw RecorderError(fmt::format(
          "no Hello frame from {} within {:g} s of opening it ({} bytes received): is the "
          "hribench firmware on the board (hribench flash), and is this the Mega's port?",
          options.port, options.hello_timeout_s, rec.bytes.size()));
    }
    if (hello && !started && seconds_since(hello_at) > kStartTimeoutS) {
      throw RecorderError(fmt::format("{}: Hello came but no Start frame within {:g} s",
                                      options.port, kStartTimeoutS));
    }
    size_t n = 0;
    const ReadStatus status = port.read(buf, sizeof buf, kPollMs, &n);
    if (status == ReadStatus::kVanished) {
      if (!started) {
        throw RecorderError(
            fmt::format("{}: the port vanished before the robot started", options.port));
      }
      rec.stop = StopReason::kVanished;
      return rec;
    }
    if (status != ReadStatus::kData) continue;
    rec.bytes.append(reinterpret_cast<const char*>(buf), n);

    frames.clear();
    stream.feed(buf, n, &frames);
    for (const tm::Frame& f : frames) {
      if (f.type == tm::Type::kHello) {
        if (started) {
          rec.stop = StopReason::kRobotReset;
          return rec;
        }
        if (f.protocol_version != tm::kProtocolVersion) {
          throw RecorderError(fmt::format(
              "{}: the robot speaks telemetry protocol {}, this hribench {}: flash this "
              "build's firmware (hribench flash)",
              options.port, f.protocol_version, tm::kProtocolVersion));
        }
        // (a board may reset twice as the port opens: every Hello is answered)
        hello = true;
        hello_at = Clock::now();
        tm::Frame config;
        config.type = tm::Type::kConfig;
        config.config = options.config;
        uint8_t wire[tm::kMaxFrame];
        const uint8_t len = tm::encode(config, wire);
        if (len == 0 || !port.write(wire, len)) {
          throw RecorderError(fmt::format("{}: cannot send the Config frame", options.port));
        }
        say(fmt::format("{}: Hello (protocol {}); sent Config ({})", options.port,
                        f.protocol_version, controller::algorithm_name(options.config.algorithm)));
      } else if (f.type == tm::Type::kConfigAck) {
        if (!f.config_from_host || f.config != options.config) {
          say(fmt::format("{}: warning: the robot runs {} ({}), not the configuration sent",
                          options.port, controller::algorithm_name(f.config.algorithm),
                          f.config_from_host ? "from the host" : "its defaults"));
        }
      } else if (f.type == tm::Type::kStart && hello && !started) {
        started = true;
        start_us = f.t_us;
        say(fmt::format("{}: started; recording for {:g} s (Ctrl-C ends it sooner)", options.port,
                        options.duration_s));
      } else if (started && has_time(f.type) &&
                 static_cast<int64_t>(static_cast<uint32_t>(f.t_us - start_us)) > duration_us) {
        rec.stop = StopReason::kDuration;
        return rec;
      }
    }
  }
}

}  // namespace hribench::lab
