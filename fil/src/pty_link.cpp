#include "hribench/fil/pty_link.h"

#include <cerrno>
#include <cstring>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include "hribench/fil/fil_runner.h"

namespace hribench::fil {

namespace tm = controller::telemetry;
using Clock = std::chrono::steady_clock;

namespace {

// how often wait_for_open looks
constexpr auto kOpenPoll = std::chrono::milliseconds(5);
// from the open to the AVR's reset: a Mega's bootloader runs first, and the program that
// opened the port sets it up (and discards stale input) meanwhile
constexpr auto kResetDelay = std::chrono::milliseconds(100);

// true while no program has the slave side open (the master sees a hang-up)
bool slave_closed(int master) {
  pollfd p{master, POLLIN, 0};
  ::poll(&p, 1, 0);
  return (p.revents & POLLHUP) != 0;
}

}  // namespace

PtyLink::PtyLink() {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    const std::string why = std::strerror(errno);
    if (master_ >= 0) ::close(master_);
    throw FilError("cannot create a pseudo-terminal: " + why);
  }
  path_ = ::ptsname(master_);
  // raw 8N1 on the slave side, as the real port's line settings; opening and closing it
  // once also makes the master report a hang-up until the program opens it
  const int slave = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave >= 0) {
    termios tio{};
    if (::tcgetattr(slave, &tio) == 0) {
      ::cfmakeraw(&tio);
      ::cfsetispeed(&tio, B115200);
      ::cfsetospeed(&tio, B115200);
      ::tcsetattr(slave, TCSANOW, &tio);
    }
    ::close(slave);
  }
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
}

PtyLink::~PtyLink() {
  if (master_ >= 0) ::close(master_);
}

bool PtyLink::wait_for_open(double timeout_s) {
  const Clock::time_point t0 = Clock::now();
  while (slave_closed(master_)) {
    if (std::chrono::duration<double>(Clock::now() - t0).count() > timeout_s) return false;
    std::this_thread::sleep_for(kOpenPoll);
  }
  std::this_thread::sleep_for(kResetDelay);
  opened_at_ = Clock::now();
  return true;
}

void PtyLink::flush() {
  size_t done = 0;
  while (done < out_.size() && !closed_) {
    const ssize_t w = ::write(master_, out_.data() + done, out_.size() - done);
    if (w > 0) {
      done += static_cast<size_t>(w);
    } else if (w < 0 && errno == EAGAIN) {
      // the program has not read yet: wait for room, or for it to go
      pollfd p{master_, POLLOUT, 0};
      ::poll(&p, 1, 100);
      if ((p.revents & POLLHUP) != 0) closed_ = true;
    } else if (!(w < 0 && errno == EINTR)) {
      closed_ = true;
    }
  }
  out_.clear();
}

std::vector<uint8_t> PtyLink::exchange(double avr_s, bool pace) {
  if (pace) {
    const Clock::time_point due = opened_at_ + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(avr_s));
    if (due > Clock::now()) std::this_thread::sleep_until(due);
  }
  std::vector<uint8_t> in;
  if (closed_) {
    out_.clear();
    return in;
  }
  flush();
  uint8_t buf[256];
  for (;;) {
    const ssize_t got = ::read(master_, buf, sizeof buf);
    if (got <= 0) break;
    in.insert(in.end(), buf, buf + got);
  }
  tm::Frame f;
  for (const uint8_t b : in) {
    if (host_decoder_.feed(b, &f) && f.type == tm::Type::kConfig) config_ = f.config;
  }
  if (slave_closed(master_)) closed_ = true;
  if (ended_ && std::chrono::duration<double>(Clock::now() - ended_at_).count() > kLingerS) {
    closed_ = true;
  }
  return in;
}

void PtyLink::end_of_run() {
  ended_ = true;
  ended_at_ = Clock::now();
}

bool PtyLink::acknowledges(const tm::Frame& ack) const {
  if (!config_) return !ack.config_from_host;
  return ack.config_from_host && ack.config == *config_;
}

}  // namespace hribench::fil
