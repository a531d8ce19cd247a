// The commands in a hostile environment: a run killed at random instants, output folders
// that cannot be written (a file in the way, a file size limit, a full disk), stdout on a
// full device, and two sweeps on one --out. What must hold: no file that looks complete
// but is not, no temporary file left behind, the OS error named, a non-zero exit.
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.h"

namespace hribench {
namespace {

namespace fs = std::filesystem;
using test_support::read;
using ::testing::HasSubstr;

/// Starts `hribench ARGS...` in `dir`, stdout and stderr to `log`; returns its pid.
pid_t spawn(const fs::path& dir, const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) std::_Exit(126);
    std::FILE* f = std::fopen(log.c_str(), "w");
    if (f) {
      ::dup2(fileno(f), STDOUT_FILENO);
      ::dup2(fileno(f), STDERR_FILENO);
    }
    std::string binary = HRIBENCH_EXE;
    std::vector<std::string> copy = args;
    std::vector<char*> argv{binary.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    std::_Exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

/// Waits until the lock file `lock` names process `pid` (DirLock writes "pid N, started
/// ..."); false if it still does not after 120 s. The wait is for a condition, not a fixed
/// time: under the sanitizers a sweep takes seconds to reach its lock, where natively it
/// takes milliseconds.
bool wait_for_lock(const fs::path& lock, pid_t pid) {
  const std::string holder = "pid " + std::to_string(pid) + ",";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (read(lock).find(holder) == std::string::npos) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

/// Every entry under `dir`, recursively, relative to it.
std::set<std::string> tree(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.insert(fs::relative(e.path(), dir).string());
  }
  return out;
}

/// The entries of `tree(dir)` whose name holds ".tmp" or ".old" (temporaries).
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& name : tree(dir)) {
    if (name.find(".tmp") != std::string::npos || name.find(".old") != std::string::npos) {
      out.push_back(name);
    }
  }
  return out;
}

class HostileEnvCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::fresh_dir(std::string("hostile-") +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    scenario_ = (test_support::source_dir() / "scenarios" / "paper-s1.yaml").string();
  }
  void TearDown() override {
    if (mounted_) ::umount2((dir_ / "full").c_str(), MNT_DETACH);
    fs::remove_all(dir_);
  }
  test_support::CommandResult run(const std::string& args, const std::string& redirect = "") {
    if (redirect.empty()) return test_support::run_in(dir_, "'" HRIBENCH_EXE "' " + args);
    // a command line of our own: stdout goes where `redirect` says
    const std::string line =
        "cd '" + dir_.string() + "' && '" HRIBENCH_EXE "' " + args + " " + redirect;
    test_support::CommandResult r;
    const int raw = std::system(line.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.err = read(dir_ / "stderr.txt");
    return r;
  }
  /// Mounts a tmpfs of `kib` KiB at DIR/full; false (the test skips) unless root may mount.
  bool mount_tiny_disk(int kib) {
    fs::create_directories(dir_ / "full");
    const std::string opts = "size=" + std::to_string(kib) + "k";
    mounted_ = ::geteuid() == 0 &&
               ::mount("tmpfs", (dir_ / "full").c_str(), "tmpfs", 0, opts.c_str()) == 0;
    return mounted_;
  }
  fs::path dir_;
  std::string scenario_;
  bool mounted_ = false;
};

TEST_F(HostileEnvCli, ARunKilledAtAnyInstantLeavesOneWholeRunOrNone) {
  // paper-s1 with range noise and dropouts, so that runs of two seeds differ in every file
  const std::string noisy = (dir_ / "noisy.yaml").string();
  test_support::write(noisy,
                      read(scenario_) + "sensors:\n  noise_sd_m: 0.01\n  dropout_prob: 0.05\n");
  scenario_ = noisy;
  // two reference runs of different seeds: whatever a killed run leaves must be one of them
  const std::vector<std::string> files = {"trace.csv", "events.csv", "missed_pings.csv",
                                          "summary.json"};
  for (const char* seed : {"1", "2"}) {
    const auto r = run("run " + scenario_ + " --seed " + seed + " --out ref" + seed);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  for (const char* f : {"trace.csv", "events.csv", "summary.json"}) {
    ASSERT_NE(read(dir_ / "ref1" / f), read(dir_ / "ref2" / f)) << f;
  }
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(run("run " + scenario_ + " --seed 1 --out out/run").status, 0);
  const auto one_run_us = std::chrono::duration_cast<std::chrono::microseconds>(
                              std::chrono::steady_clock::now() - start)
                              .count();

  // kill runs that replace it after random delays up to a whole run (seeded: repeatable)
  std::mt19937 rng(11);
  std::uniform_int_distribution<long> delay_us(0, one_run_us + 5000);
  int complete = 0, absent = 0, killed = 0;
  for (int i = 0; i < 60; ++i) {
    const std::string seed = i % 2 == 0 ? "2" : "1";
    const pid_t pid =
        spawn(dir_, {"run", scenario_, "--seed", seed, "--out", "out/run"}, dir_ / "log.txt");
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    killed += ::kill(pid, SIGKILL) == 0 ? 1 : 0;
    wait_for(pid);
    // out/ holds the run (old or new, whole), and at most temporaries named as such
    for (const auto& e : fs::directory_iterator(dir_ / "out")) {
      const std::string name = e.path().filename().string();
      EXPECT_TRUE(name == "run" || name.rfind("run.tmp", 0) == 0 || name.rfind("run.old", 0) == 0)
          << name;
    }
    if (!fs::exists(dir_ / "out" / "run")) {
      ++absent;  // only between the two renames of a file system without exchange
      continue;
    }
    const std::string summary = read(dir_ / "out" / "run" / "summary.json");
    const fs::path ref = summary == read(dir_ / "ref1" / "summary.json") ? "ref1" : "ref2";
    for (const auto& f : files) {
      EXPECT_EQ(read(dir_ / "out" / "run" / f), read(dir_ / ref / f))
          << "kill " << i << ": " << f << " is not of the run its summary.json names";
    }
    EXPECT_EQ(fs::directory_iterator(dir_ / "out" / "run") == fs::directory_iterator(), false);
    ++complete;
  }
  EXPECT_EQ(complete + absent, 60);
  EXPECT_GT(killed, 0);
  // the next run clears what killed runs left
  ASSERT_EQ(run("run " + scenario_ + " --out out/run").status, 0);
  EXPECT_THAT(temporaries(dir_ / "out"), ::testing::IsEmpty());
}

TEST_F(HostileEnvCli, OutOnAnExistingFileIsRefusedAndLeavesItAlone) {
  test_support::write(dir_ / "afile", "mine\n");
  auto r = run("run " + scenario_ + " --out afile");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("cannot write afile: it exists and is not a folder"));
  EXPECT_EQ(read(dir_ / "afile"), "mine\n");
  // a run under a file: the OS error is named
  r = run("run " + scenario_ + " --out afile/run");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("Not a directory"));
  EXPECT_THAT(temporaries(dir_), ::testing::IsEmpty());
  // a folder of other files is not replaced by a run
  fs::create_directories(dir_ / "notes");
  test_support::write(dir_ / "notes" / "todo.txt", "x\n");
  r = run("run " + scenario_ + " --out notes");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("holds files but no run"));
  EXPECT_EQ(tree(dir_ / "notes"), (std::set<std::string>{"todo.txt"}));
}

TEST_F(HostileEnvCli, AFileSizeLimitNamesTheErrorAndLeavesNoTemporaries) {
  // ulimit -f 8: no file beyond 8 KiB; trace.csv is far larger
  const auto r = test_support::run_in(
      dir_, "ulimit -f 8 && '" HRIBENCH_EXE "' run " + scenario_ + " --out big");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("File too large"));
  EXPECT_FALSE(fs::exists(dir_ / "big"));
  EXPECT_THAT(temporaries(dir_), ::testing::IsEmpty());
  // calibrate under the same limit: its PNG cannot be whole, so no "Wrote"
  const std::string table = (test_support::source_dir() / "data" / "paper-table3.csv").string();
  const auto c = test_support::run_in(
      dir_, "ulimit -f 8 && '" HRIBENCH_EXE "' calibrate " + table + " --out cal");
  if (c.err.find("not installed") == std::string::npos) {
    EXPECT_NE(c.status, 0) << c.out;
    EXPECT_THAT(c.out, ::testing::Not(HasSubstr(".png")));
    EXPECT_FALSE(fs::exists(dir_ / "cal" / "calibration.png"));
  }
  EXPECT_THAT(temporaries(dir_), ::testing::IsEmpty());
}

TEST_F(HostileEnvCli, StdoutOnAFullDeviceIsAnError) {
  const std::string table = (test_support::source_dir() / "data" / "paper-table3.csv").string();
  auto r = run("calibrate " + table + " --json --out c", ">/dev/full 2>stderr.txt");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("cannot write to standard output: No space left on device"));
  r = run("run " + scenario_ + " --out r", ">/dev/full 2>stderr.txt");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("No space left on device"));
}

TEST_F(HostileEnvCli, AFullDiskFailsLoudlyAndLeavesNoTornFiles) {
  if (!mount_tiny_disk(48)) GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  const std::string table = (test_support::source_dir() / "data" / "paper-table3.csv").string();
  for (const std::string& cmd :
       {"calibrate " + table + " --out full/cal", std::string("drive --table3 --out full/t3"),
        "run " + scenario_ + " --out full/run"}) {
    const auto r = run(cmd);
    EXPECT_NE(r.status, 0) << cmd << "\n" << r.out;
    EXPECT_THAT(r.out, ::testing::Not(HasSubstr(".png"))) << cmd;
    // the OS error, or gnuplot's image cut short (gnuplot itself exits 0 then)
    EXPECT_THAT(r.err, ::testing::AnyOf(HasSubstr("No space left on device"),
                                        HasSubstr("incomplete image (is the disk full?)")))
        << cmd;
    EXPECT_THAT(temporaries(dir_ / "full"), ::testing::IsEmpty()) << cmd;
    for (const auto& name : tree(dir_ / "full")) {
      // any image left is whole
      if (name.ends_with(".png")) {
        EXPECT_TRUE(test_support::is_png(dir_ / "full" / name)) << name;
      }
      if (name.ends_with(".svg")) {
        EXPECT_TRUE(test_support::is_gnuplot_svg(dir_ / "full" / name)) << name;
      }
    }
    EXPECT_FALSE(fs::exists(dir_ / "full" / "run")) << cmd;
  }
}

TEST_F(HostileEnvCli, AReadOnlyFolderNamesTheErrorAndLeavesNothing) {
  // root ignores chmod, so a read-only tmpfs stands for a read-only folder
  fs::create_directories(dir_ / "ro");
  if (::geteuid() != 0 ||
      ::mount("tmpfs", (dir_ / "ro").c_str(), "tmpfs", MS_RDONLY, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs (needs root)";
  }
  const auto r = run("run " + scenario_ + " --out ro/run");
  const auto c =
      run("calibrate " + (test_support::source_dir() / "data" / "paper-table3.csv").string() +
          " --out ro/cal");
  ::umount2((dir_ / "ro").c_str(), MNT_DETACH);
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("Read-only file system"));
  EXPECT_EQ(c.status, 1);
  EXPECT_THAT(c.err, HasSubstr("Read-only file system"));
  EXPECT_THAT(tree(dir_ / "ro"), ::testing::IsEmpty());
}

TEST_F(HostileEnvCli, TwoSweepsOnOneOutTheSecondRefusesNamingTheFirst) {
  const std::string sweep = (test_support::source_dir() / "tests/sweep/data/resume.yaml").string();
  const pid_t first = spawn(dir_, {"sweep", sweep, "--out", "sw", "--no-report"}, dir_ / "a.txt");
  // wait until the first holds the lock
  const bool locked = wait_for_lock(dir_ / "sw" / "hribench.lock", first);
  if (!locked) {
    ::kill(first, SIGKILL);
    wait_for(first);
  }
  ASSERT_TRUE(locked) << "the first sweep never took its lock: " << read(dir_ / "a.txt");
  const auto second = run("sweep " + sweep + " --out sw --no-report");
  const int status = wait_for(first);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read(dir_ / "a.txt");
  EXPECT_EQ(second.status, 1);
  EXPECT_THAT(second.err, HasSubstr("sw is in use by another process (pid " +
                                    std::to_string(first) + ", started "));
  EXPECT_THAT(second.err, HasSubstr(" UTC: hribench sweep "));
  // the first finished alone: every run once, and the lock is gone
  EXPECT_FALSE(fs::exists(dir_ / "sw" / "hribench.lock"));
  const auto again = run("sweep " + sweep + " --out sw --no-report");
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("1500 runs, 1500 resumed, 0 run"));
}

TEST_F(HostileEnvCli, TheLockOfAKilledSweepDoesNotBlock) {
  const std::string sweep = (test_support::source_dir() / "tests/sweep/data/resume.yaml").string();
  const pid_t first = spawn(dir_, {"sweep", sweep, "--out", "sw", "--no-report"}, dir_ / "a.txt");
  const bool locked = wait_for_lock(dir_ / "sw" / "hribench.lock", first);
  ::kill(first, SIGKILL);
  wait_for(first);
  ASSERT_TRUE(locked) << "the sweep never took its lock: " << read(dir_ / "a.txt");
  // the killed sweep's lock file stays, naming a dead process; it blocks nobody
  EXPECT_THAT(read(dir_ / "sw" / "hribench.lock"), HasSubstr("pid " + std::to_string(first)));
  const auto again = run("sweep " + sweep + " --out sw --no-report");
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("1500 runs"));
  EXPECT_FALSE(fs::exists(dir_ / "sw" / "hribench.lock"));
}

}  // namespace
}  // namespace hribench
