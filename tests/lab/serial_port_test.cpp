// The serial layer on an in-process pseudo-terminal pair: the test holds the master (the
// robot's end), the code under test opens the slave as it opens /dev/ttyACM0.
#include "hribench/lab/serial_port.h"

#include <atomic>
#include <chrono>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "hribench/lab/frame_stream.h"
#include "hribench/lab/recorder.h"
#include "hribench/lab/recording.h"
#include "lab_test_support.h"
#include "test_support.h"

namespace hribench::lab {
namespace {

using namespace test;
using std::chrono::milliseconds;

// a pty pair; the slave's own descriptor is closed, so only the code under test holds it
struct PtyPair {
  int master = -1;
  std::string path;
  PtyPair() {
    int slave = -1;
    char name[256];
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0)
      throw std::runtime_error("openpty");
    path = name;
    ::close(slave);
  }
  ~PtyPair() { close_master(); }
  void close_master() {
    if (master >= 0) ::close(master);
    master = -1;
  }
  void write(const std::string& bytes) const {
    ASSERT_EQ(::write(master, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  // waits until someone opened the slave side (the master's hang-up clears)
  void wait_for_open() const {
    for (int i = 0; i < 400; ++i) {
      pollfd p{master, POLLIN, 0};
      ::poll(&p, 1, 0);
      if ((p.revents & POLLHUP) == 0) return;
      std::this_thread::sleep_for(milliseconds(5));
    }
  }
};

// reads from `port` until `n` frames are decoded (or 2 s pass)
std::vector<tm::Frame> read_frames(SerialPort& port, FrameStream& stream, size_t n) {
  std::vector<tm::Frame> frames;
  uint8_t buf[64];
  for (int i = 0; i < 40 && frames.size() < n; ++i) {
    size_t got = 0;
    if (port.read(buf, sizeof buf, 50, &got) == ReadStatus::kData) stream.feed(buf, got, &frames);
  }
  return frames;
}

TEST(SerialPort, FramesSplitAcrossReadsComeOutWhole) {
  PtyPair pty;
  SerialPort port(pty.path);
  const std::string bytes =
      wire(hello()) + wire(wheels(1000, 100, -100, 0)) + wire(ping(2000, 3, 1234));
  FrameStream stream;
  std::vector<tm::Frame> frames;
  uint8_t buf[64];
  // one byte at a time: every frame is split across reads
  for (const char c : bytes) {
    pty.write(std::string(1, c));
    size_t got = 0;
    ASSERT_EQ(port.read(buf, sizeof buf, 1000, &got), ReadStatus::kData);
    stream.feed(buf, got, &frames);
  }
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].type, tm::Type::kHello);
  EXPECT_EQ(frames[1].drive[1], -100);
  EXPECT_EQ(frames[2].sensor, 3);
  EXPECT_EQ(frames[2].echo_us, 1234);
  EXPECT_EQ(stream.counts().bad_frames, 0u);
}

TEST(SerialPort, RawModePassesEveryByteValue) {
  PtyPair pty;
  SerialPort port(pty.path);
  // line endings, XON/XOFF, ^C and 0xFF would be eaten or changed by a cooked tty
  const std::string bytes = std::string("\r\n\x11\x13\x03\x04\xff\x00", 8);
  pty.write(bytes);
  std::string got;
  uint8_t buf[16];
  for (int i = 0; i < 20 && got.size() < bytes.size(); ++i) {
    size_t n = 0;
    if (port.read(buf, sizeof buf, 50, &n) == ReadStatus::kData)
      got.append(reinterpret_cast<char*>(buf), n);
  }
  EXPECT_EQ(got, bytes);
}

TEST(SerialPort, GarbageAndBadChecksumsBetweenFramesAreCountedAndSkipped) {
  PtyPair pty;
  SerialPort port(pty.path);
  std::string bad = wire(wheels(500, 1, 2, 3));
  bad.back() = static_cast<char>(bad.back() ^ 0x5A);  // the CRC
  pty.write("noise" + wire(timed(tm::Type::kStart, 100)) + bad + "\x01\x02" +
            wire(ping(900, 0, 580)) + std::string(1, static_cast<char>(tm::kSync)) + "x" +
            wire(timed(tm::Type::kLoop, 1000)));
  FrameStream stream;
  const std::vector<tm::Frame> frames = read_frames(port, stream, 3);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].type, tm::Type::kStart);
  EXPECT_EQ(frames[1].type, tm::Type::kPing);
  EXPECT_EQ(frames[2].type, tm::Type::kLoop);
  EXPECT_GE(stream.counts().bad_frames, 1u);
  EXPECT_GE(stream.counts().skipped_bytes, 7u);  // "noise" and the two bytes at least
}

TEST(FrameStream, CountsDroppedFramesAndTimeGaps) {
  FrameStream stream;
  tm::Frame dropped;
  dropped.type = tm::Type::kDropped;
  dropped.dropped = 7;
  // 0.5 s apart: no gap; then 1.5 s: one gap; then back in time: another
  const std::string bytes =
      wire(timed(tm::Type::kStart, 0)) + wire(timed(tm::Type::kLoop, 500000)) + wire(dropped) +
      wire(timed(tm::Type::kLoop, 2000000)) + wire(timed(tm::Type::kLoop, 1000000));
  std::vector<tm::Frame> frames;
  stream.feed(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), &frames);
  EXPECT_EQ(frames.size(), 5u);
  EXPECT_EQ(stream.counts().dropped_frames, 7u);
  EXPECT_EQ(stream.counts().time_gaps, 2u);
}

TEST(SerialPort, ClosedPeerIsAVanishedPort) {
  PtyPair pty;
  SerialPort port(pty.path);
  pty.write(wire(hello()));
  pty.close_master();
  uint8_t buf[64];
  size_t n = 0;
  ReadStatus s = ReadStatus::kTimeout;
  // the bytes written before the close may or may not still be there; then the end
  for (int i = 0; i < 10 && s != ReadStatus::kVanished; ++i)
    s = port.read(buf, sizeof buf, 100, &n);
  EXPECT_EQ(s, ReadStatus::kVanished);
  EXPECT_FALSE(port.write(buf, 1));
}

TEST(SerialPort, ClearErrorsForMissingBusyAndNonTtyPorts) {
  auto message = [](const std::string& path) {
    try {
      SerialPort port(path);
    } catch (const SerialError& e) {
      return std::string(e.what());
    }
    return std::string("opened");
  };
  EXPECT_NE(message("/dev/ttyNO_SUCH_PORT").find("no such port"), std::string::npos);
  const auto dir = test_support::fresh_dir("serial-port");
  test_support::write(dir / "plain.txt", "not a tty\n");
  EXPECT_NE(message((dir / "plain.txt").string()).find("not a tty"), std::string::npos);
  PtyPair pty;
  SerialPort first(pty.path);
  EXPECT_NE(message(pty.path).find("busy"), std::string::npos);
}

// a robot on the master side: answers the recorder as the firmware does, then "pulls its
// cable" (closes the master) after `frames_after_start` frames
void fake_robot(PtyPair& pty, int frames_after_start, std::atomic<bool>& got_config) {
  pty.wait_for_open();
  std::this_thread::sleep_for(milliseconds(50));
  pty.write(wire(hello()));
  tm::Decoder decoder;
  tm::Frame f;
  uint8_t b = 0;
  for (int i = 0; i < 400 && !got_config; ++i) {
    pollfd p{pty.master, POLLIN, 0};
    if (::poll(&p, 1, 5) > 0 && ::read(pty.master, &b, 1) == 1 && decoder.feed(b, &f) &&
        f.type == tm::Type::kConfig) {
      got_config = true;
    }
  }
  pty.write(wire(ack(f.config)) + wire(timed(tm::Type::kStart, 5000000)));
  for (int k = 0; k < frames_after_start; ++k) {
    pty.write(wire(timed(tm::Type::kLoop, 5000000 + 10000 * (k + 1))));
  }
  std::this_thread::sleep_for(milliseconds(200));
  pty.close_master();
}

TEST(Recorder, OutlivesAVanishedPortAndKeepsTheBytes) {
  PtyPair pty;
  std::atomic<bool> got_config{false};
  std::thread robot(fake_robot, std::ref(pty), 50, std::ref(got_config));
  RecordOptions options;
  options.port = pty.path;
  options.config.algorithm = controller::AlgorithmId::kBaseFirst;
  options.duration_s = 60.0;
  RawRecording rec;
  EXPECT_NO_THROW(rec = record_port(options));
  robot.join();
  EXPECT_TRUE(got_config);
  EXPECT_EQ(rec.stop, StopReason::kVanished);

  // the bytes hold the whole run up to the cable pull, 0.5 s: 50 loops, the last of which
  // ends with the run (a loop ending at the run's end is not counted, as in a FIL run)
  RecordingSettings settings;
  settings.scenario.name = "lab";
  settings.duration_s = 60.0;
  settings.stop = rec.stop;
  const RecordedRun run = decode_recording(rec.bytes, settings);
  EXPECT_EQ(run.run.summary.loops, 49);
  EXPECT_DOUBLE_EQ(run.run.summary.duration_s, 0.5);
  EXPECT_TRUE(run.stats.config_from_host);
  EXPECT_EQ(run.stats.config.algorithm, controller::AlgorithmId::kBaseFirst);
  EXPECT_EQ(run.run.algorithm, "base-first");
}

TEST(Recorder, NoHelloIsAClearErrorAfterTheTimeout) {
  PtyPair pty;
  RecordOptions options;
  options.port = pty.path;
  options.duration_s = 1.0;
  options.hello_timeout_s = 0.3;
  try {
    record_port(options);
    FAIL() << "recorded without a Hello";
  } catch (const RecorderError& e) {
    EXPECT_NE(std::string(e.what()).find("no Hello frame from " + pty.path + " within 0.3 s"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hribench::lab
