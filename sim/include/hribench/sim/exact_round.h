// Rounding to the nearest whole number, halves away from zero, with the bits of
// std::llround and without its library call: a run rounds times to microseconds on every
// ping (sim::ping, NativeBoard::ping_echo_us), and the call was about 2 % of a single-person
// run's instructions.
#ifndef HRIBENCH_SIM_EXACT_ROUND_H_
#define HRIBENCH_SIM_EXACT_ROUND_H_

#include <cmath>
#include <cstdint>

namespace hribench::sim {

/// std::llround(x), the same result for every x: the nearest integer, halves away from
/// zero. Inline for |x| < 2^52; larger magnitudes, infinities and NaN go to std::llround.
inline int64_t llround_exact(double x) {
  // below 2^52 the cast truncates without overflow, and x - trunc(x) is x's fraction,
  // whose bits are some of x's own: the subtraction is exact, so comparing it with 0.5
  // decides as llround does (x + 0.5 would round 0.49999999999999994 up)
  if (!(std::abs(x) < 0x1p52)) return std::llround(x);
  const int64_t t = static_cast<int64_t>(x);
  const double fraction = x - static_cast<double>(t);
  if (fraction >= 0.5) return t + 1;
  if (fraction <= -0.5) return t - 1;
  return t;
}

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_EXACT_ROUND_H_
