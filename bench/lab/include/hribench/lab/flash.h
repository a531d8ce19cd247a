// Uploading the firmware to the Mega 2560 with avrdude through its USB serial port
// (`hribench flash`, docs/lab.md): which port, whether it is free, the avrdude command line,
// and running avrdude with its messages passed through.
#ifndef HRIBENCH_LAB_FLASH_H_
#define HRIBENCH_LAB_FLASH_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hribench::lab {

/// The serial ports a Mega can appear as: DEV_DIR/ttyACM* (its own USB chip, an ATmega16U2)
/// and DEV_DIR/ttyUSB* (clones with a CH340 or FTDI chip), sorted by name. `dev_dir`
/// defaults to /dev; tests give a folder of their own.
std::vector<std::filesystem::path> find_serial_ports(const std::filesystem::path& dev_dir = "/dev");

/// Why `port` cannot be used now, or nullopt when it can: it does not exist, cannot be
/// opened (no permission: the dialout group), is held exclusively (EBUSY) or is open in
/// another process (named with its pid and program, found through /proc/PID/fd; processes of
/// other users are seen only by root).
std::optional<std::string> port_problem(const std::filesystem::path& port);

/// The avrdude arguments that write `elf` to the Mega's flash through `port` with its
/// bootloader's settings: -p atmega2560 -c wiring -b 115200 -D (no chip erase, which the
/// stk500v2 bootloader does not do; it erases page by page as it writes). avrdude 7.1
/// reads the ELF itself (format `e`), so no conversion to Intel hex is needed.
std::vector<std::string> avrdude_arguments(const std::filesystem::path& port,
                                           const std::filesystem::path& elf);

/// `argv` as one line a POSIX shell would take: arguments with characters outside
/// [A-Za-z0-9_./:=+@%,-] single-quoted.
std::string shell_line(const std::vector<std::string>& argv);

/// The first executable NAME on PATH, or nullopt.
std::optional<std::filesystem::path> find_on_path(const std::string& name);

/// How a program run by run_program ended.
struct ProgramResult {
  int status = -1;         ///< Exit status, 128 + the signal that ended it, -1: not started.
  bool timed_out = false;  ///< It was still running at the timeout and was stopped.
};

/// Runs `program` with `arguments` (its stdin, stdout and stderr are ours, so its progress
/// and messages reach the user as it prints them) and waits for it, at most `timeout_s`
/// seconds (0, the default: without a limit). A program still running then gets SIGTERM,
/// and SIGKILL 2 s later if it has not ended; the result says timed_out.
ProgramResult run_program(const std::filesystem::path& program,
                          const std::vector<std::string>& arguments, double timeout_s = 0.0);

}  // namespace hribench::lab

#endif  // HRIBENCH_LAB_FLASH_H_
