#include "hribench/io/files.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <sys/stat.h>

#include <csignal>
#include <cstdio>  // renameat2, RENAME_EXCHANGE (glibc 2.28+)

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

namespace hribench::io {

std::optional<std::string> read_file(const std::filesystem::path& path) {
  std::error_code ec;
  // an ifstream opens a directory on Linux and then reads nothing: refuse it here
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return std::move(text).str();
}

std::optional<std::string> read_file(const std::filesystem::path& path, size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  if (std::filesystem::is_regular_file(path, ec)) {
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes) {
      errno = EFBIG;
      return std::nullopt;
    }
  }
  // read in blocks, so that a file that grows, a pipe or a device stops at the limit too
  std::string text;
  char block[1 << 16];
  while (in) {
    in.read(block, sizeof block);
    text.append(block, static_cast<size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      errno = EFBIG;
      return std::nullopt;
    }
  }
  if (in.bad()) return std::nullopt;
  return text;
}

void write_all(int fd, const std::string& text, const std::filesystem::path& path) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(fmt::format("cannot write {}: {}", path.string(), strerror(errno)));
    }
    done += static_cast<size_t>(n);
  }
}

void sync_dir(const std::filesystem::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text,
                       Durability durability) {
  const std::filesystem::path tmp = path.string() + fmt::format(".tmp{}", ::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    // the file asked for, not the staging name beside it: that is the path the user gave
    throw std::runtime_error(fmt::format("cannot write {}: {}", path.string(), strerror(errno)));
  }
  try {
    write_all(fd, text, tmp);
    if (durability == Durability::kSynced && ::fsync(fd) != 0) {
      throw std::runtime_error(fmt::format("cannot write {}: {}", tmp.string(), strerror(errno)));
    }
  } catch (...) {
    ::close(fd);
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  // close reports errors a file system defers (NFS, quotas)
  if (::close(fd) != 0 || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error(fmt::format("cannot write {}: {}", path.string(), strerror(err)));
  }
  if (durability == Durability::kSynced) sync_dir(path.parent_path());
}

namespace {

/// The PID of a staging folder's name NAME.tmpPID or NAME.oldPID of `name`; 0 otherwise.
pid_t staging_pid(const std::string& entry, const std::string& name) {
  for (const char* tag : {".tmp", ".old"}) {
    const std::string prefix = name + tag;
    if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) continue;
    long pid = 0;
    for (size_t i = prefix.size(); i < entry.size(); ++i) {
      if (entry[i] < '0' || entry[i] > '9' || pid > 1'000'000'000) return 0;
      pid = pid * 10 + (entry[i] - '0');
    }
    return static_cast<pid_t>(pid);
  }
  return 0;
}

/// Removes the staging folders of `dir` left by processes that are gone.
void remove_stale_staging(const std::filesystem::path& dir) {
  std::error_code ec;
  const std::string name = dir.filename().string();
  const std::filesystem::path parent = dir.parent_path().empty() ? "." : dir.parent_path();
  for (const auto& e : std::filesystem::directory_iterator(parent, ec)) {
    const pid_t pid = staging_pid(e.path().filename().string(), name);
    // kill(pid, 0) fails with ESRCH when no process has that PID
    if (pid > 0 && pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      std::filesystem::remove_all(e.path(), ignored);
    }
  }
}

[[noreturn]] void fail_dir(const std::filesystem::path& dir, const char* what, int err) {
  throw std::runtime_error(
      fmt::format("cannot write {}: {}: {}", dir.string(), what, strerror(err)));
}

}  // namespace

StagedDir::StagedDir(const std::filesystem::path& dir) : dir_(dir) {
  // "out/run/" names the folder "out/run"
  if (!dir_.has_filename()) dir_ = dir_.parent_path();
  const std::filesystem::path parent =
      dir_.parent_path().empty() ? std::filesystem::path(".") : dir_.parent_path();
  const std::string name = dir_.filename().string();
  if (name.empty() || name == "." || name == "..") {
    throw std::runtime_error(fmt::format(
        "cannot write {}: name a folder of its own (not '.', '..' or '/')", dir.string()));
  }
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) fail_dir(dir_, "cannot create its parent folder", ec.value());
  if (std::filesystem::exists(dir_, ec) && !std::filesystem::is_directory(dir_, ec)) {
    fail_dir(dir_, "it exists and is not a folder", ENOTDIR);
  }
  remove_stale_staging(dir_);
  staged_ = dir_.parent_path() / fmt::format("{}.tmp{}", name, ::getpid());
  std::filesystem::remove_all(staged_, ec);
  if (::mkdir(staged_.c_str(), 0755) != 0) fail_dir(staged_, "cannot create it", errno);
}

StagedDir::~StagedDir() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove_all(staged_, ignored);
}

void StagedDir::commit() {
  std::error_code ec;
  if (::rename(staged_.c_str(), dir_.c_str()) == 0) {
    // DIR was absent or an empty folder
    committed_ = true;
    return;
  }
  if (errno != EEXIST && errno != ENOTEMPTY) fail_dir(dir_, "cannot rename it into place", errno);
  if (::renameat2(AT_FDCWD, staged_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS) fail_dir(dir_, "cannot exchange it", errno);
    // no exchange on this file system: DIR aside, then the new one in its place
    const std::filesystem::path old =
        dir_.parent_path() / fmt::format("{}.old{}", dir_.filename().string(), ::getpid());
    std::filesystem::remove_all(old, ec);
    if (::rename(dir_.c_str(), old.c_str()) != 0) fail_dir(dir_, "cannot move it aside", errno);
    if (::rename(staged_.c_str(), dir_.c_str()) != 0) {
      const int err = errno;
      ::rename(old.c_str(), dir_.c_str());  // put the old one back
      fail_dir(dir_, "cannot rename it into place", err);
    }
    committed_ = true;
    std::filesystem::remove_all(old, ec);
    return;
  }
  // the staging name now holds the old contents
  committed_ = true;
  std::filesystem::remove_all(staged_, ec);
}

void ignore_file_size_signal() {
  std::signal(SIGXFSZ, SIG_IGN);
}

}  // namespace hribench::io
