// A file that grows by whole lines: the rows of a sweep's results.csv and of a search's
// runs.csv, appended as each run finishes, so a killed process keeps every finished row.
#ifndef HRIBENCH_IO_APPEND_FILE_H_
#define HRIBENCH_IO_APPEND_FILE_H_

#include <filesystem>
#include <string>

namespace hribench::io {

/// An existing file opened for appending (O_APPEND), held from construction to
/// destruction. Each append() is one write(2) of a complete line, so a process killed at
/// any instant leaves whole lines only (a torn last line can come from a crash of the
/// machine only, which the readers drop on resume). sync() is fdatasync; close() syncs and
/// closes, and the destructor does so when close() was not called (an exception leaving the
/// writer's scope), so every appended row is synced however the writer ends.
class AppendFile {
 public:
  /// Opens `path`, which must exist; throws std::runtime_error "cannot append to PATH:
  /// OS error" when it cannot be opened.
  explicit AppendFile(const std::filesystem::path& path);
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  /// close() unless already closed.
  ~AppendFile();

  /// Appends all of `line` by one write (write_all, files.h); throws std::runtime_error
  /// naming the file and the OS error on failure.
  void append(const std::string& line);
  /// fdatasync: what is appended so far survives a power cut. Best effort, like the
  /// folder syncs of files.h: a failure shows at the next append or at the final rewrite.
  void sync();
  /// sync() and close the file; append() and sync() must not follow. Calling it again does
  /// nothing.
  void close();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace hribench::io

#endif  // HRIBENCH_IO_APPEND_FILE_H_
