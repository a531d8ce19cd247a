// Loads the firmware ELF into a simavr ATmega2560.
#ifndef HRIBENCH_FIL_ELF_LOADER_H_
#define HRIBENCH_FIL_ELF_LOADER_H_

#include <cstdint>
#include <memory>
#include <string>

#include <sim_avr.h>

namespace hribench::fil {

/// Frees a simavr core made by load_avr_elf.
struct AvrDeleter {
  void operator()(avr_t* avr) const;
};
/// A simavr core that is freed with its owner.
using AvrPtr = std::unique_ptr<avr_t, AvrDeleter>;

/// Makes an ATmega2560 at kAvrHz (avr_clock.h) with the firmware at `elf_path` in flash,
/// ready to run: simavr's logging quiet (HRIBENCH_FIL_VERBOSE=1 shows its errors) and its
/// real-time pacing off. Throws FilError when the file cannot be read, is not an AVR ELF,
/// or simavr cannot load it.
/// `hang_addr`, when given, receives the data-space address of the firmware's fault hook
/// hribench_fil_hang (firmware/mega_board.h), 0 when the ELF has none.
AvrPtr load_avr_elf(const std::string& elf_path, uint16_t* hang_addr = nullptr);

}  // namespace hribench::fil

#endif  // HRIBENCH_FIL_ELF_LOADER_H_
