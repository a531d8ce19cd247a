#include "hribench/lab/flash.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "hribench/io/files.h"

namespace hribench::lab {
namespace {

namespace fs = std::filesystem;

// "1234 (screen)": the processes other than this one that hold `port` open.
std::vector<std::string> holders(const fs::path& port) {
  std::error_code ec;
  const fs::path target = fs::canonical(port, ec);
  if (ec) return {};
  std::vector<std::string> out;
  const std::string self = std::to_string(::getpid());
  for (const fs::directory_entry& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.empty() || !std::all_of(pid.begin(), pid.end(), ::isdigit) || pid == self) continue;
    std::error_code fd_ec;
    for (const fs::directory_entry& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      const fs::path held = fs::read_symlink(fd.path(), link_ec);
      if (link_ec || held != target) continue;
      std::string comm = io::read_file(proc.path() / "comm").value_or("?");
      if (!comm.empty() && comm.back() == '\n') comm.pop_back();
      out.push_back(fmt::format("{} ({})", pid, comm));
      break;
    }
  }
  return out;
}

bool plain(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./:=+@%,-", c) != nullptr;
}

}  // namespace

std::vector<fs::path> find_serial_ports(const fs::path& dev_dir) {
  std::vector<fs::path> ports;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dev_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("ttyACM", 0) == 0 || name.rfind("ttyUSB", 0) == 0) ports.push_back(e.path());
  }
  std::sort(ports.begin(), ports.end());
  return ports;
}

std::optional<std::string> port_problem(const fs::path& port) {
  // O_NONBLOCK: a serial port without carrier would otherwise block the open
  const int fd = ::open(port.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOENT)
      return fmt::format("{}: no such port (is the board plugged in?)", port.string());
    if (e == EACCES) {
      return fmt::format(
          "{}: permission denied (add yourself to the port's group, usually dialout: sudo "
          "usermod -aG dialout $USER, then log in again)",
          port.string());
    }
    if (e == EBUSY) {
      return fmt::format("{}: busy (another program holds it exclusively; close it)",
                         port.string());
    }
    return fmt::format("{}: cannot open it: {}", port.string(), std::strerror(e));
  }
  ::close(fd);
  const std::vector<std::string> users = holders(port);
  if (!users.empty()) {
    return fmt::format(
        "{}: busy, open in process {} (a serial monitor or `hribench record`?); close it and "
        "try again",
        port.string(), fmt::join(users, ", "));
  }
  return std::nullopt;
}

std::vector<std::string> avrdude_arguments(const fs::path& port, const fs::path& elf) {
  return {"-p",
          "atmega2560",
          "-c",
          "wiring",
          "-b",
          "115200",
          "-D",
          "-P",
          port.string(),
          "-U",
          fmt::format("flash:w:{}:e", elf.string())};
}

std::string shell_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const std::string& a : argv) {
    if (!line.empty()) line += ' ';
    if (!a.empty() && std::all_of(a.begin(), a.end(), plain)) {
      line += a;
      continue;
    }
    line += '\'';
    for (char c : a) line += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += '\'';
  }
  return line;
}

std::optional<fs::path> find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  const std::string all = path;
  size_t start = 0;
  while (start <= all.size()) {
    const size_t end = std::min(all.find(':', start), all.size());
    const fs::path dir = end > start ? fs::path(all.substr(start, end - start)) : fs::path(".");
    const fs::path candidate = dir / name;
    if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
    start = end + 1;
  }
  return std::nullopt;
}

ProgramResult run_program(const fs::path& program, const std::vector<std::string>& arguments,
                          double timeout_s) {
  std::vector<std::string> argv_text = {program.string()};
  argv_text.insert(argv_text.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  ProgramResult result;
  const pid_t pid = ::fork();
  if (pid < 0) return result;
  if (pid == 0) {
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  // poll every 10 ms: a flash takes seconds, and this keeps the wait free of signals
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  const auto limit = std::chrono::duration<double>(timeout_s);
  int status = 0;
  bool terminated = false;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, timeout_s > 0.0 ? WNOHANG : 0);
    if (done == pid) break;
    if (done < 0) {
      if (errno == EINTR) continue;
      return result;
    }
    const auto waited = Clock::now() - started;
    if (!terminated && waited >= limit) {
      ::kill(pid, SIGTERM);
      terminated = true;
      result.timed_out = true;
    } else if (terminated && waited >= limit + std::chrono::seconds(2)) {
      ::kill(pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (WIFEXITED(status)) result.status = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.status = 128 + WTERMSIG(status);
  return result;
}

}  // namespace hribench::lab
