#include "elf_loader.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <sim_elf.h>

#include "avr_clock.h"
#include "hribench/fil/fil_runner.h"

namespace hribench::fil {
namespace {

// simavr logs through a global hook; keep it quiet unless asked
void quiet_logger(avr_t* /*avr*/, const int level, const char* format, va_list ap) {
  if (level <= LOG_ERROR && std::getenv("HRIBENCH_FIL_VERBOSE") != nullptr) {
    std::vfprintf(stderr, format, ap);
  }
}

// the default sleep hook calls usleep to pace the simulation in real time; we want speed
void no_sleep(avr_t* /*avr*/, avr_cycle_count_t /*how_long*/) {}

// simavr's ELF loader prints to stdout (and, through perror, to stderr): point the file
// descriptor at /dev/null while it runs; the harness reports failures itself
class FdSilencer {
 public:
  explicit FdSilencer(int fd) : fd_(fd) {
    std::fflush(nullptr);
    saved_ = ::dup(fd_);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (null_fd >= 0) {
      ::dup2(null_fd, fd_);
      ::close(null_fd);
    }
  }
  ~FdSilencer() {
    std::fflush(nullptr);
    if (saved_ >= 0) {
      ::dup2(saved_, fd_);
      ::close(saved_);
    }
  }
  FdSilencer(const FdSilencer&) = delete;
  FdSilencer& operator=(const FdSilencer&) = delete;

 private:
  int fd_;
  int saved_ = -1;
};

// Throws unless `path` is a readable ELF file for the AVR (e_machine 83), so a wrong file
// gets a clear message instead of whatever simavr would make of it.
void check_avr_elf(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw FilError("firmware " + path + ": " + std::strerror(errno));
  }
  unsigned char header[20] = {};
  const size_t n = std::fread(header, 1, sizeof header, f);
  std::fclose(f);
  if (n < sizeof header || std::memcmp(header,
                                       "\x7f"
                                       "ELF",
                                       4) != 0) {
    throw FilError("firmware " + path + ": not an ELF file (give the .elf, not the .hex)");
  }
  constexpr unsigned kEmAvr = 83;
  if ((header[18] | (header[19] << 8)) != kEmAvr) {
    throw FilError("firmware " + path + ": an ELF for another processor, not the AVR");
  }
}

}  // namespace

void AvrDeleter::operator()(avr_t* avr) const {
  avr_terminate(avr);
  // simavr 1.6's avr_terminate frees the IRQs of its peripherals (their names and notify
  // hooks with them) but not the IRQs that live inside the core: those of the interrupt
  // table and those of every interrupt vector (the watchdog's reset hooks one
  // of these at every reset), nor the pool that lists them all. The memory they sit in is
  // still ours until `avr` is freed, so free what hangs off them here; then a run leaves
  // nothing behind and LeakSanitizer needs no suppression that could hide a leak of ours.
  for (uint8_t v = 0; v < avr->interrupts.vector_count; ++v) {
    avr_free_irq(avr->interrupts.vector[v]->irq, AVR_INT_IRQ_COUNT);
  }
  avr_free_irq(avr->interrupts.irq, AVR_INT_IRQ_COUNT);
  std::free(avr->irq_pool.irq);
  std::free(avr);
}

AvrPtr load_avr_elf(const std::string& elf_path, uint16_t* hang_addr) {
  avr_global_logger_set(&quiet_logger);
  auto fw = std::make_unique<elf_firmware_t>();
  std::memset(fw.get(), 0, sizeof(elf_firmware_t));
  check_avr_elf(elf_path);
  FdSilencer quiet_stdout(1), quiet_stderr(2);
  if (elf_read_firmware(elf_path.c_str(), fw.get()) != 0) {
    throw FilError("firmware " + elf_path + ": simavr cannot load this ELF");
  }
  // Arduino ELFs carry no .mmcu section: name the part and its clock here
  std::snprintf(fw->mmcu, sizeof fw->mmcu, "%s", "atmega2560");
  fw->frequency = static_cast<uint32_t>(kAvrHz);
  AvrPtr avr(avr_make_mcu_by_name(fw->mmcu));
  if (avr == nullptr) throw FilError("simavr has no atmega2560 core");
  avr_init(avr.get());
  avr_load_firmware(avr.get(), fw.get());
  // the simulated part holds copies of flash and EEPROM; the rest of what the ELF reader
  // allocated (the symbol table, fuses, lock bits) is ours to free
  std::free(fw->flash);
  std::free(fw->eeprom);
  std::free(fw->fuse);
  std::free(fw->lockbits);
  if (hang_addr != nullptr) *hang_addr = 0;
#if ELF_SYMBOLS
  for (uint32_t i = 0; i < fw->symbolcount; ++i) {
    // data symbols sit at 0x800000 + their SRAM address in the linker's flat space
    if (hang_addr != nullptr && std::strcmp(fw->symbol[i]->symbol, "hribench_fil_hang") == 0) {
      *hang_addr = static_cast<uint16_t>(fw->symbol[i]->addr & 0xFFFF);
    }
    std::free(fw->symbol[i]);
  }
  std::free(fw->symbol);
#endif
  avr->frequency = static_cast<uint32_t>(kAvrHz);
  avr->sleep = &no_sleep;
  avr->log = LOG_NONE;
  return avr;
}

}  // namespace hribench::fil
