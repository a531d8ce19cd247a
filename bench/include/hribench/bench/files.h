// Whole-file reads and writes, the one place the bench touches files byte for byte.
#ifndef HRIBENCH_BENCH_FILES_H_
#define HRIBENCH_BENCH_FILES_H_

#include <filesystem>
#include <optional>
#include <string>

namespace hribench::bench {

/// The whole file, bytes as they are; nullopt when it cannot be opened or read (a directory
/// included). errno tells why when the open failed.
std::optional<std::string> read_file(const std::filesystem::path& path);

/// Writes `text` to `path` through a temporary file and a rename, so a reader (or a
/// killed process) never leaves or sees a torn file.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

}  // namespace hribench::bench

#endif  // HRIBENCH_BENCH_FILES_H_
