#include "hribench/lab/serial_port.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <fmt/format.h>

namespace hribench::lab {
namespace {

std::string open_failure(const std::string& path, int err) {
  switch (err) {
    case ENOENT:
    case ENXIO:
    case ENODEV:
      return fmt::format(
          "serial port {}: no such port (is the robot plugged in? ls /dev/ttyACM* "
          "/dev/ttyUSB*)",
          path);
    case EBUSY:
      return fmt::format("serial port {}: busy (another program has it open)", path);
    case EACCES:
    case EPERM:
      return fmt::format(
          "serial port {}: permission denied (add yourself to the dialout group: "
          "sudo adduser $USER dialout, then log in again)",
          path);
    default:
      return fmt::format("serial port {}: {}", path, std::strerror(err));
  }
}

}  // namespace

SerialPort::SerialPort(const std::string& path) : path_(path) {
  // non-blocking: open must not wait for a modem's carrier, reads wait in poll instead
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw SerialError(open_failure(path, errno));
  auto fail = [&](const std::string& message) {
    ::close(fd_);
    fd_ = -1;
    throw SerialError(message);
  };
  if (!::isatty(fd_)) fail(fmt::format("serial port {}: not a tty", path));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    fail(fmt::format("serial port {}: busy (another program holds its lock)", path));
  }
  // further opens by others fail with EBUSY while we hold it (root excepted)
  ::ioctl(fd_, TIOCEXCL);

  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) {
    fail(fmt::format("serial port {}: cannot read its settings: {}", path, std::strerror(errno)));
  }
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, B115200);
  ::cfsetospeed(&tio, B115200);
  if (::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    fail(fmt::format("serial port {}: cannot set 115200 8N1 raw: {}", path, std::strerror(errno)));
  }
  // bytes from before the open (a previous run) are not this run's
  ::tcflush(fd_, TCIFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

ReadStatus SerialPort::read(uint8_t* out, size_t size, int timeout_ms, size_t* n) {
  *n = 0;
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready < 0) return errno == EINTR ? ReadStatus::kTimeout : ReadStatus::kVanished;
  if (ready == 0) return ReadStatus::kTimeout;
  // data first: bytes that arrived before a hang-up are still delivered
  const ssize_t got = ::read(fd_, out, size);
  if (got > 0) {
    *n = static_cast<size_t>(got);
    return ReadStatus::kData;
  }
  if (got < 0 && (errno == EAGAIN || errno == EINTR)) return ReadStatus::kTimeout;
  // EIO, or end of file after POLLIN/POLLHUP: the device or the other end is gone
  return ReadStatus::kVanished;
}

bool SerialPort::write(const uint8_t* data, size_t size) {
  size_t done = 0;
  while (done < size) {
    const ssize_t w = ::write(fd_, data + done, size - done);
    if (w > 0) {
      done += static_cast<size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno == EAGAIN) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, 1000) <= 0 || (p.revents & (POLLHUP | POLLERR)) != 0) return false;
      continue;
    }
    return false;
  }
  return true;
}

}  // namespace hribench::lab
