#include "hribench/io/dir_lock.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "hribench/io/files.h"

namespace hribench::io {
namespace {

/// Now as "2026-12-15 09:10:00 UTC".
std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

/// Whether `fd` is still the file at `path` (a holder that finished removes it, and a
/// lock on the removed file would lock nothing).
bool is_file_at(int fd, const std::filesystem::path& path) {
  struct stat by_fd {};
  struct stat by_path {};
  return ::fstat(fd, &by_fd) == 0 && ::stat(path.c_str(), &by_path) == 0 &&
         by_fd.st_dev == by_path.st_dev && by_fd.st_ino == by_path.st_ino;
}

}  // namespace

DirLock::DirLock(const std::filesystem::path& dir, const std::string& holder,
                 const std::string& name)
    : path_(dir / name) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
  }
  // retry when the file was removed between our open and our lock
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw std::runtime_error(
          fmt::format("cannot create the lock file {}: {}", path_.string(), strerror(errno)));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      std::string who = read_file(path_).value_or("");
      ::close(fd);
      if (err != EWOULDBLOCK) {
        throw std::runtime_error(fmt::format("cannot lock {}: {}", path_.string(), strerror(err)));
      }
      while (!who.empty() && (who.back() == '\n' || who.back() == '\r')) who.pop_back();
      throw DirLockedError(fmt::format(
          "{} is in use by another process ({}); wait for it to finish, or choose another "
          "--out",
          dir.string(), who.empty() ? "it has not said who it is yet" : who));
    }
    if (!is_file_at(fd, path_)) {
      ::close(fd);
      continue;
    }
    fd_ = fd;
    const std::string text = fmt::format("pid {}, started {}: {}\n", ::getpid(), utc_now(), holder);
    if (::ftruncate(fd_, 0) != 0 ||
        ::pwrite(fd_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
      const int err = errno;
      ::unlink(path_.c_str());
      ::close(fd_);
      throw std::runtime_error(
          fmt::format("cannot write the lock file {}: {}", path_.string(), strerror(err)));
    }
    return;
  }
  throw std::runtime_error(fmt::format("cannot lock {}: it keeps being removed", path_.string()));
}

DirLock::~DirLock() {
  if (fd_ < 0) return;
  // remove while still holding the lock: a process that opened the file meanwhile finds
  // it gone after its flock and tries again
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace hribench::io
