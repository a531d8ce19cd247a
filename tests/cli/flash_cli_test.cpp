// hribench flash without a board: the exact avrdude line (--dry-run), the serial ports it
// would choose, a busy port, no avrdude, and avrdude failing against a pseudo-terminal that
// is not a bootloader (its message passed on, exit status 1).
#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "hribench/lab/flash.h"
#include "test_support.h"

namespace hribench {
namespace {

namespace fs = std::filesystem;

using Result = test_support::CommandResult;

class FlashCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::fresh_dir("flash-cli");
    // an ELF header is all flash checks before avrdude reads the file
    test_support::write(dir_ / "fw.elf", std::string("\x7f"
                                                     "ELF",
                                                     4) +
                                             std::string(60, '\0'));
  }
  void TearDown() override { fs::remove_all(dir_); }
  Result run(const std::string& args, const std::string& env = "") {
    return test_support::run_in(dir_, env + " '" HRIBENCH_EXE "' " + args);
  }
  fs::path dir_;
};

// A pseudo-terminal whose far end this test holds; the near end (the "port") is closed, so
// only the command under test has it open.
struct Pty {
  Pty() {
    int slave = -1;
    EXPECT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
    name = ::ttyname(slave);
    ::close(slave);
    ::fcntl(master, F_SETFD, FD_CLOEXEC);
  }
  ~Pty() { ::close(master); }
  int master = -1;
  std::string name;
};

TEST(FlashPorts, FindsTtyAcmAndTtyUsbOnlySorted) {
  const fs::path dev = test_support::fresh_dir("flash-dev");
  for (const char* name : {"ttyUSB1", "ttyS0", "ttyACM0", "tty", "ttyUSB0", "null"}) {
    test_support::write(dev / name, "");
  }
  const std::vector<fs::path> ports = lab::find_serial_ports(dev);
  ASSERT_EQ(ports.size(), 3u);
  EXPECT_EQ(ports[0], dev / "ttyACM0");
  EXPECT_EQ(ports[1], dev / "ttyUSB0");
  EXPECT_EQ(ports[2], dev / "ttyUSB1");
  EXPECT_TRUE(lab::find_serial_ports(dev / "nowhere").empty());
  fs::remove_all(dev);
}

TEST(FlashPorts, ShellLineQuotesWhatAShellWouldSplit) {
  EXPECT_EQ(lab::shell_line({"avrdude", "-P", "/dev/ttyACM0", "-U", "flash:w:a b.elf:e"}),
            "avrdude -P /dev/ttyACM0 -U 'flash:w:a b.elf:e'");
  EXPECT_EQ(lab::shell_line({"it's"}), "'it'\\''s'");
}

TEST_F(FlashCli, DryRunPrintsTheExactAvrdudeLine) {
  const Result r = run("flash --dry-run --port /dev/ttyACM3 --elf fw.elf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out,
            "avrdude -p atmega2560 -c wiring -b 115200 -D -P /dev/ttyACM3 -U "
            "flash:w:fw.elf:e\n");
}

TEST_F(FlashCli, ADryRunNeedsNoPort) {
  // the one port of this machine when it has exactly one, else PORT with a note why
  const Result r = run("flash --dry-run --elf fw.elf");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string head = "avrdude -p atmega2560 -c wiring -b 115200 -D -P ";
  const std::string tail = " -U flash:w:fw.elf:e\n";
  ASSERT_EQ(r.out.substr(0, head.size()), head) << r.out;
  ASSERT_GE(r.out.size(), head.size() + tail.size()) << r.out;
  EXPECT_EQ(r.out.substr(r.out.size() - tail.size()), tail) << r.out;
  const std::string port = r.out.substr(head.size(), r.out.size() - head.size() - tail.size());
  const std::vector<fs::path> ports = lab::find_serial_ports();
  if (ports.size() == 1) {
    EXPECT_EQ(port, ports.front().string());
    EXPECT_EQ(r.err, "");
  } else {
    EXPECT_EQ(port, "PORT");
    EXPECT_NE(r.err.find("the line says PORT in its place (give --port PORT)"), std::string::npos)
        << r.err;
  }
}

TEST_F(FlashCli, AMissingOrForeignElfIsBadInputNamingTheFile) {
  Result r = run("flash --dry-run --port /dev/ttyACM3 --elf none.elf");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("hribench: none.elf: cannot read the firmware"), std::string::npos) << r.err;
  test_support::write(dir_ / "fw.hex", ":00000001FF\n");
  r = run("flash --dry-run --port /dev/ttyACM3 --elf fw.hex");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("hribench: fw.hex: not an ELF file"), std::string::npos) << r.err;
}

TEST_F(FlashCli, APortThatIsGoneOrBusyFailsBeforeAvrdude) {
  Result r = run("flash --port /dev/ttyACM-none --elf fw.elf");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/dev/ttyACM-none: no such port"), std::string::npos) << r.err;

  // this test holds the port open: flash names this process
  int master = -1, slave = -1;
  ASSERT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  const std::string name = ::ttyname(slave);
  ::fcntl(slave, F_SETFD, FD_CLOEXEC);  // held here, not by the shell that runs flash
  ::fcntl(master, F_SETFD, FD_CLOEXEC);
  r = run("flash --port " + name + " --elf fw.elf");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(name + ": busy, open in process " + std::to_string(::getpid())),
            std::string::npos)
      << r.err;
  ::close(slave);
  ::close(master);
}

TEST_F(FlashCli, NoAvrdudeSaysWhereToGetIt) {
  const Pty pty;
  const Result r = run("flash --port " + pty.name + " --elf fw.elf", "PATH=/nonexistent-hribench");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("avrdude is not installed (Debian package avrdude"), std::string::npos)
      << r.err;
}

// The far end answers every STK500v2 message with a well-formed reply that is not the
// sign-on avrdude asks for (answer id 0x01), so avrdude gives up at once ("cannot
// communicate with device") rather than after six 5 s timeouts against a silent port:
// avrdude 7.1 has no option that bounds the wiring programmer's retries.
TEST_F(FlashCli, AvrdudeFailingOnAPortThatIsNoBootloaderPassesItsMessageOn) {
  if (!lab::find_on_path("avrdude")) GTEST_SKIP() << "avrdude is not installed";
  const Pty pty;
  std::atomic<bool> stop{false};
  std::thread peer([&] {
    std::string buf;
    while (!stop) {
      pollfd p{pty.master, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0 || !(p.revents & POLLIN)) continue;
      char chunk[256];
      const ssize_t n = ::read(pty.master, chunk, sizeof chunk);
      if (n <= 0) {
        ::usleep(10000);  // no one has the port open yet (EIO)
        continue;
      }
      buf.append(chunk, static_cast<size_t>(n));
      // MESSAGE_START 0x1b, sequence, size (2 bytes), TOKEN 0x0e, body, checksum
      for (size_t i; (i = buf.find('\x1b')) != std::string::npos && buf.size() >= i + 5;) {
        const size_t size =
            (static_cast<unsigned char>(buf[i + 2]) << 8) | static_cast<unsigned char>(buf[i + 3]);
        if (buf.size() < i + 6 + size) break;
        unsigned char reply[8] = {
            0x1b, static_cast<unsigned char>(buf[i + 1]), 0, 2, 0x0e, 0x01, 0xc0, 0};
        for (int k = 0; k < 7; ++k) reply[7] ^= reply[k];
        ASSERT_EQ(::write(pty.master, reply, sizeof reply), 8);
        buf.erase(0, i + 6 + size);
      }
    }
  });
  const Result r = run("flash --port " + pty.name + " --elf fw.elf");
  stop = true;
  peer.join();
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.out.find("avrdude -p atmega2560 -c wiring -b 115200 -D -P " + pty.name),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("avrdude error: cannot communicate with device"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("hribench: avrdude failed (exit status 1); its messages are above"),
            std::string::npos)
      << r.err;
}

// avrdude can hang for good on a port whose other end has gone: flash stops it at its
// --timeout with a message that says so. The avrdude here is a stand-in that never ends.
TEST_F(FlashCli, AnAvrdudeThatHangsIsStoppedAtTheTimeout) {
  const Pty pty;
  fs::create_directories(dir_ / "bin");
  test_support::write(dir_ / "bin" / "avrdude", "#!/bin/sh\nexec sleep 60\n");
  fs::permissions(dir_ / "bin" / "avrdude", fs::perms::owner_all);
  const auto started = std::chrono::steady_clock::now();
  const Result r = run("flash --port " + pty.name + " --elf fw.elf --timeout 1",
                       "PATH='" + (dir_ / "bin").string() + "':\"$PATH\"");
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("hribench: avrdude did not finish within 1 s and was stopped: is " +
                       pty.name + " a Mega 2560 with its bootloader, still plugged in?"),
            std::string::npos)
      << r.err;
  // stopped by SIGTERM at once, not waited for (sleep 60)
  EXPECT_LT(took_s, 20.0);
  EXPECT_GE(took_s, 1.0);
}

TEST_F(FlashCli, ATimeoutOutsideOneSecondToAnHourIsRefused) {
  for (const char* bad : {"0", "-5", "7200", "nan", "x"}) {
    const Result r =
        run(std::string("flash --dry-run --port /dev/ttyACM3 --elf fw.elf --timeout ") + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--timeout"), std::string::npos) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace hribench
