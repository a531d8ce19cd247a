// An exclusive lock on an output folder, so that two processes never write one folder at
// once (two sweeps on one --out would interleave their rows of results.csv).
#ifndef HRIBENCH_IO_DIR_LOCK_H_
#define HRIBENCH_IO_DIR_LOCK_H_

#include <filesystem>
#include <stdexcept>
#include <string>

namespace hribench::io {

/// The folder is locked by another live process.
class DirLockedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An flock(2) on DIR/NAME (default "hribench.lock"), held from construction to
/// destruction. The file holds who holds the lock ("pid 1234, started 2026-12-15 09:10:00
/// UTC: hribench sweep ..."), for the message a second process gets. The kernel drops an
/// flock when its process dies, however it dies, so the file a killed process leaves
/// behind never blocks anyone: a stale lock is simply taken over. The holder removes the
/// file when it is done.
class DirLock {
 public:
  /// Creates DIR when it is missing and takes the lock; `holder` says what takes it
  /// ("hribench sweep sweeps/a.yaml"). Throws DirLockedError naming the holder when
  /// another process holds it, std::runtime_error naming the OS error when DIR or the
  /// file cannot be made.
  DirLock(const std::filesystem::path& dir, const std::string& holder,
          const std::string& name = "hribench.lock");
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;
  /// Removes the file and drops the lock.
  ~DirLock();

  /// The lock file.
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace hribench::io

#endif  // HRIBENCH_IO_DIR_LOCK_H_
