#include "hribench/core/serial_fault.h"

#include <cmath>

namespace hribench::core {
namespace {

// the same uniform draw as sim::ping's: 53 bits of one 64-bit output
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::mt19937_64 boot_stream(uint64_t seed, int boot, SerialDirection direction) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32),
                    static_cast<uint32_t>(boot), static_cast<uint32_t>(direction)};
  return std::mt19937_64(seq);
}

}  // namespace

SerialLink::SerialLink(const std::vector<FaultSpec>& faults, sim::WorldState& state) {
  for (const FaultSpec& f : faults) {
    if (f.target == FaultTarget::kSerial) faults_.push_back(f);
  }
  if (faults_.empty()) return;
  seed_ = state.rng();
  start_boot(0);
}

void SerialLink::start_boot(int boot) {
  up_ = boot_stream(seed_, boot, SerialDirection::kUp);
  down_ = boot_stream(seed_, boot, SerialDirection::kDown);
}

std::optional<int64_t> SerialLink::carry(SerialDirection direction, int64_t t_us) {
  std::mt19937_64& rng = direction == SerialDirection::kUp ? up_ : down_;
  bool lost = false;
  int64_t delay_us = 0;
  for (const FaultSpec& f : faults_) {
    const double u = f.type == FaultType::kLoss ? uniform01(rng) : 0.0;
    if (!f.active_at(t_us)) continue;
    if (f.type == FaultType::kLoss && u < f.prob) lost = true;
    if (f.type == FaultType::kDelay) delay_us += std::llround(f.delay_ms * 1e3);
  }
  if (lost) return std::nullopt;
  return delay_us;
}

}  // namespace hribench::core
