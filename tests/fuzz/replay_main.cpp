// Runs a fuzz target over files, without libFuzzer: the normal test suite replays every
// seed and every crash reproducer kept in regressions/ through it (tests/fuzz/CMakeLists).
// Arguments are files or folders (every file in a folder, in name order; a missing one is
// skipped). A defect
// aborts, crashes or hangs as under the fuzzer; a clean pass prints how many inputs ran.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

/// Runs the target on the bytes of `path`.
void replay(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::printf("replaying %s (%zu bytes)\n", path.string().c_str(), bytes.size());
  std::fflush(stdout);
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  size_t n = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg(argv[i]);
    // a target without reproducers has no regressions/NAME folder
    if (!std::filesystem::exists(arg)) continue;
    if (!std::filesystem::is_directory(arg)) {
      replay(arg);
      ++n;
      continue;
    }
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(arg)) {
      if (e.is_regular_file()) files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) replay(f);
    n += files.size();
  }
  std::printf("%zu inputs replayed, none failed\n", n);
  return 0;
}
