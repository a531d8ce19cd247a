// The simulated ATmega2560's clock, which every firmware-in-the-loop model counts in.
#ifndef HRIBENCH_FIL_AVR_CLOCK_H_
#define HRIBENCH_FIL_AVR_CLOCK_H_

#include <cstdint>

namespace hribench::fil {

/// AVR clock of the Mega 2560, Hz.
constexpr uint64_t kAvrHz = 16'000'000;
/// AVR cycles per microsecond.
constexpr uint64_t kCyclesPerUs = kAvrHz / 1'000'000;

}  // namespace hribench::fil

#endif  // HRIBENCH_FIL_AVR_CLOCK_H_
