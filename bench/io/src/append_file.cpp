// Appending whole lines to a file (append_file.h).
#include "hribench/io/append_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "hribench/io/files.h"

namespace hribench::io {

AppendFile::AppendFile(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) {
    throw std::runtime_error(
        fmt::format("cannot append to {}: {}", path.string(), std::strerror(errno)));
  }
}

AppendFile::~AppendFile() {
  close();
}

void AppendFile::append(const std::string& line) {
  write_all(fd_, line, path_);
}

void AppendFile::sync() {
  ::fdatasync(fd_);
}

void AppendFile::close() {
  if (fd_ < 0) return;
  sync();
  ::close(fd_);
  fd_ = -1;
}

}  // namespace hribench::io
