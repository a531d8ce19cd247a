// Helpers the tests share: scratch folders, the source tree, file checks.
#ifndef HRIBENCH_TESTS_TEST_SUPPORT_H_
#define HRIBENCH_TESTS_TEST_SUPPORT_H_

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <stdexcept>

#include <sys/wait.h>
#include <unistd.h>
#include "hribench/controller/algorithms.h"

namespace hribench::test_support {

/// The id of the registered algorithm called `name`; throws when this build has none (ids
/// past the paper's two are places in the registry, not names in an enum).
inline controller::AlgorithmId algorithm_named(const char* name) {
  controller::AlgorithmId id;
  if (!controller::find_algorithm(name, &id)) {
    throw std::runtime_error(fmt::format("no algorithm '{}' in this build", name));
  }
  return id;
}

/// The project's source folder (ctest sets HRIBENCH_SOURCE_DIR), else the working folder.
inline std::filesystem::path source_dir() {
  const char* s = std::getenv("HRIBENCH_SOURCE_DIR");
  return s ? std::filesystem::path(s) : std::filesystem::current_path();
}

/// An empty folder under the system's temporary folder, unique to this process and `tag`.
inline std::filesystem::path fresh_dir(const std::string& tag) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / fmt::format("hribench-{}-{}", tag, ::getpid());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// A whole file as text ("" when it cannot be read).
inline std::string read(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

/// Writes `text` to `p`.
inline void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

/// The file starts with the PNG signature and is more than a header.
inline bool is_png(const std::filesystem::path& p) {
  const std::string s = read(p);
  return s.size() > 1000 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

/// The file is an SVG document that gnuplot wrote.
inline bool is_gnuplot_svg(const std::filesystem::path& p) {
  const std::string s = read(p);
  return s.find("<svg") != std::string::npos && s.find("Gnuplot") != std::string::npos &&
         s.find("</svg>") != std::string::npos;
}

/// How a command ended and what it printed.
struct CommandResult {
  int status = -1;       ///< Exit status; -1 when it did not exit normally.
  std::string out, err;  ///< stdout and stderr.
};

/// Runs the shell command line `command` in `dir`, its stdout and stderr to stdout.txt and
/// stderr.txt there.
inline CommandResult run_in(const std::filesystem::path& dir, const std::string& command) {
  const std::string line = "cd '" + dir.string() + "' && " + command + " >stdout.txt 2>stderr.txt";
  CommandResult r;
  const int raw = std::system(line.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read(dir / "stdout.txt");
  r.err = read(dir / "stderr.txt");
  return r;
}

}  // namespace hribench::test_support

#endif  // HRIBENCH_TESTS_TEST_SUPPORT_H_
