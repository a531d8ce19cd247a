// Whole-file reads and writes, the one place the bench touches files byte for byte. Every
// library of the bench (plot, core, repro, sweep) writes through here, so the rules of a
// complete file (temporary file, rename, optional fsync) live in one place.
#ifndef HRIBENCH_IO_FILES_H_
#define HRIBENCH_IO_FILES_H_

#include <filesystem>
#include <optional>
#include <string>

namespace hribench::io {

/// The whole file, bytes as they are; nullopt when it cannot be opened or read (a directory
/// included). errno tells why when the open failed.
std::optional<std::string> read_file(const std::filesystem::path& path);

/// read_file of at most `max_bytes`: a longer file (or a pipe or device that gives more) is
/// nullopt with errno EFBIG, found without reading it (its size, for a regular file) or
/// after max_bytes + 1 bytes, so a huge or endless input cannot exhaust memory.
std::optional<std::string> read_file(const std::filesystem::path& path, size_t max_bytes);

/// How hard write_file_atomic works for the file to survive a crash.
enum class Durability {
  kAtomic,  ///< A reader never sees a torn file; a power cut may lose the new contents.
  kSynced,  ///< Also fsync of the file and of its folder before returning: after a power
            ///< cut the file holds either the old or the new contents, never neither.
};

/// Writes `text` to `path` through a temporary file (PATH.tmpPID) and a rename, so a reader
/// (or a killed process) never sees or leaves a torn file under `path`. Throws
/// std::runtime_error naming the file and the OS error when a write fails; the temporary
/// file is removed then.
void write_file_atomic(const std::filesystem::path& path, const std::string& text,
                       Durability durability = Durability::kAtomic);

/// Writes all of `text` to the open descriptor `fd` (retrying short writes and EINTR);
/// throws std::runtime_error naming `path` and the OS error on failure.
void write_all(int fd, const std::string& text, const std::filesystem::path& path);

/// A folder written whole or not at all. Its files are written into a temporary sibling,
/// DIR.tmpPID, and commit() puts that in the place of DIR in one step: an atomic exchange
/// (renameat2 RENAME_EXCHANGE) when DIR exists, a rename when it does not. A process killed
/// at any instant therefore leaves DIR holding either all of the old files or all of the
/// new ones, never a mix; what it leaves besides is a DIR.tmpPID folder, which the next
/// StagedDir of the same DIR removes when process PID is gone. On a file system without
/// the exchange, DIR is renamed aside (DIR.oldPID) first, so a kill between the two renames
/// leaves no DIR at all rather than a mixed one.
class StagedDir {
 public:
  /// Creates DIR's parents and the empty staging folder; throws std::runtime_error naming
  /// the folder and the OS error.
  explicit StagedDir(const std::filesystem::path& dir);
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;
  /// Removes the staging folder unless committed.
  ~StagedDir();

  /// The folder to write the files into.
  const std::filesystem::path& path() const { return staged_; }
  /// Puts the staged folder in the place of DIR, whose old contents are then removed.
  /// Throws std::runtime_error naming DIR and the OS error (the staging folder is removed).
  void commit();

 private:
  std::filesystem::path dir_;
  std::filesystem::path staged_;
  bool committed_ = false;
};

/// Tells SIGXFSZ to be ignored, so that a write beyond the file size limit (ulimit -f)
/// fails with EFBIG, which the writers here report, instead of killing the process.
void ignore_file_size_signal();

/// fsync of a folder, so a rename or a new file in it survives a power cut. Best effort:
/// a folder that cannot be opened is left alone.
void sync_dir(const std::filesystem::path& dir);

}  // namespace hribench::io

#endif  // HRIBENCH_IO_FILES_H_
