// `hribench sweep` as a user runs it: bad input, and a sweep killed in the middle (SIGKILL
// or SIGINT) that keeps every finished row, never a torn one, and resumes to the bytes of
// an uninterrupted sweep.
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "hribench/sweep/expansion.h"
#include "hribench/sweep/results.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace hribench::sweep {
namespace {

using test_support::read;
using test_support::source_dir;

/// Starts `hribench ARGS...` with stdout and stderr to `log`; returns its pid.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::FILE* f = std::fopen(log.c_str(), "w");
    if (f) {
      ::dup2(fileno(f), STDOUT_FILENO);
      ::dup2(fileno(f), STDERR_FILENO);
    }
    std::vector<char*> argv;
    std::string binary = HRIBENCH_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    std::_Exit(127);
  }
  return pid;
}

/// Waits for `pid`; returns the raw wait status.
int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

size_t count_lines(const fs::path& p) {
  const std::string t = read(p);
  return static_cast<size_t>(std::count(t.begin(), t.end(), '\n'));
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("hribench-sweep-cli-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    sweep_file_ = (source_dir() / "tests/sweep/data/resume.yaml").string();
  }
  void TearDown() override { fs::remove_all(root_); }
  static void TearDownTestSuite() { fs::remove_all(reference_dir()); }

  /// The folder of one uninterrupted sweep, shared by the tests of this suite.
  static fs::path reference_dir() {
    return fs::temp_directory_path() /
           ("hribench-sweep-cli-" + std::to_string(::getpid()) + "-reference");
  }

  /// results.csv of the uninterrupted sweep (run on first use).
  std::string reference_results() {
    if (!fs::exists(reference_dir() / "results.csv")) {
      EXPECT_EQ(sweep_to_end(reference_dir()), 0);
    }
    return read(reference_dir() / "results.csv");
  }

  /// Runs the sweep into `dir` to the end; returns the exit status.
  int sweep_to_end(const fs::path& dir) {
    const int st =
        wait_for(spawn({"sweep", sweep_file_, "--out", dir.string(), "--jobs", "2", "--no-report"},
                       root_ / "log.txt"));
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  }

  /// Starts the sweep into `dir`, sends `sig` once results.csv holds more than 50 rows, and
  /// returns the wait status.
  int sweep_and_signal(const fs::path& dir, int sig, const fs::path& log) {
    const pid_t pid =
        spawn({"sweep", sweep_file_, "--out", dir.string(), "--jobs", "2", "--no-report"}, log);
    const fs::path results = dir / "results.csv";
    while (!(fs::exists(results) && count_lines(results) > 51)) {
      if (::waitpid(pid, nullptr, WNOHANG) == pid) {
        ADD_FAILURE() << "the sweep ended before it could be interrupted";
        return 0;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ::kill(pid, sig);
    return wait_for(pid);
  }

  /// Checks that an interrupted results.csv holds only complete, valid rows.
  size_t check_no_torn_row(const fs::path& dir) {
    const Sweep s = load_sweep_file(sweep_file_);
    // allow_torn_tail = false: a torn last row would throw
    const ResultsFile f = read_results_file(dir / "results.csv", s, false);
    EXPECT_FALSE(f.torn_tail);
    EXPECT_GT(f.rows.size(), 50u);
    EXPECT_LT(f.rows.size(), s.num_runs());
    return f.rows.size();
  }

  fs::path root_;
  std::string sweep_file_;
};

TEST_F(SweepCli, KilledSweepKeepsWholeRowsAndResumesToTheSameResults) {
  const std::string whole = reference_results();
  const int st = sweep_and_signal(root_ / "killed", SIGKILL, root_ / "killed.txt");
  ASSERT_TRUE(WIFSIGNALED(st));
  EXPECT_EQ(WTERMSIG(st), SIGKILL);
  check_no_torn_row(root_ / "killed");
  ASSERT_EQ(sweep_to_end(root_ / "killed"), 0);
  EXPECT_NE(read(root_ / "log.txt").find("1500 runs, "), std::string::npos);
  EXPECT_EQ(read(root_ / "killed/results.csv"), whole);
  EXPECT_EQ(read(root_ / "killed/sweep.expanded.yaml"),
            read(reference_dir() / "sweep.expanded.yaml"));
}

TEST_F(SweepCli, InterruptedSweepSaysHowToResumeAndDoes) {
  const std::string whole = reference_results();
  const int st = sweep_and_signal(root_ / "int", SIGINT, root_ / "int.txt");
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  const size_t kept = check_no_torn_row(root_ / "int");
  const std::string said = read(root_ / "int.txt");
  EXPECT_NE(said.find("interrupted"), std::string::npos) << said;
  EXPECT_NE(said.find("keeps " + std::to_string(kept) + " of 1500 runs"), std::string::npos)
      << said;
  ASSERT_EQ(sweep_to_end(root_ / "int"), 0);
  EXPECT_NE(read(root_ / "log.txt").find(std::to_string(kept) + " resumed"), std::string::npos);
  EXPECT_EQ(read(root_ / "int/results.csv"), whole);
}

TEST_F(SweepCli, BadSweepExitsTwoNamingFileLineColumnAndWritesNothing) {
  const fs::path bad = source_dir() / "tests/sweep/data/bad-value.yaml";
  const fs::path out = root_ / "never";
  const int st = wait_for(spawn({"sweep", bad.string(), "--out", out.string()}, root_ / "e.txt"));
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 2);
  const std::string said = read(root_ / "e.txt");
  EXPECT_NE(said.find("bad-value.yaml:4:45:"), std::string::npos) << said;
  EXPECT_FALSE(fs::exists(out));

  const int shard = wait_for(
      spawn({"sweep", sweep_file_, "--out", out.string(), "--shard", "3/2"}, root_ / "s.txt"));
  EXPECT_EQ(WEXITSTATUS(shard), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace hribench::sweep
