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

/// fsync of a folder, so a rename or a new file in it survives a power cut. Best effort:
/// a folder that cannot be opened is left alone.
void sync_dir(const std::filesystem::path& dir);

}  // namespace hribench::io

#endif  // HRIBENCH_IO_FILES_H_
