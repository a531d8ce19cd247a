#include "hribench/controller/sweep.h"

namespace hribench {
namespace controller {

void sweep_all(Board& board, SweepRanges* out) {
  for (uint8_t k = 0; k < kNumSensors; ++k) out->range_mm[k] = kFreeRangeMm;
  for (uint8_t k = 0; k < kNumSensors && board.running(); ++k) {
    const uint16_t r = echo_to_range_mm(board.ping_echo_us(k));
    if (r != 0) out->range_mm[k] = r < kFreeRangeMm ? r : kFreeRangeMm;
  }
}

uint8_t nearest_sensor(const SweepRanges& s) {
  // the smallest first, then the lowest index within the tolerance of it: a two-pass rule,
  // so the choice does not depend on the order of comparisons
  uint16_t least = s.range_mm[0];
  for (uint8_t k = 1; k < kNumSensors; ++k) {
    if (s.range_mm[k] < least) least = s.range_mm[k];
  }
  for (uint8_t k = 0; k < kNumSensors; ++k) {
    if (s.range_mm[k] <= least + kTieToleranceMm) return k;
  }
  return 0;  // unreachable: the smallest itself qualifies
}

}  // namespace controller
}  // namespace hribench
