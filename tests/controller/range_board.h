// A scripted board for the algorithms that read all six sensors: each sensor reads a set
// range until told otherwise, every call is logged as text, and time advances by the echo
// and by waits as on the robot; the host can end the run after a number of pings. With
// helpers that spell expected logs.
#ifndef HRIBENCH_TESTS_CONTROLLER_RANGE_BOARD_H_
#define HRIBENCH_TESTS_CONTROLLER_RANGE_BOARD_H_

#include <string>
#include <vector>

#include <fmt/format.h>

#include "hribench/controller/board.h"

namespace hribench::controller {

class RangeBoard final : public Board {
 public:
  /// Sensor `sensor` (0-based) reads `range_mm` from now on; 0 = nothing heard.
  void set_range(int sensor, int range_mm) { range_mm_[sensor] = range_mm; }
  /// Every sensor hears nothing from now on.
  void clear() {
    for (int& r : range_mm_) r = 0;
  }
  /// running() turns false once `n` more pings have been made (default: never).
  void stop_after_pings(int n) { pings_left_ = n; }

  uint32_t now_us() override { return t_us_; }
  uint32_t ping_echo_us(uint8_t sensor) override {
    if (pings_left_ > 0) --pings_left_;
    const int r = range_mm_[sensor];
    // the inverse of echo_to_range_mm, rounded to the nearest microsecond
    const uint32_t echo = r == 0 ? 38000u : static_cast<uint32_t>(r * 10000.0 / 1716.0 + 0.5);
    log.push_back(fmt::format("ping {}", sensor + 1));
    t_us_ += echo;
    return echo;
  }
  void set_wheels(const int8_t d[kNumWheels]) override {
    log.push_back(fmt::format("wheels {} {} {}", d[0], d[1], d[2]));
    for (int i = 0; i < kNumWheels; ++i) drive[i] = d[i];
  }
  void set_arm(ArmPose p) override {
    log.push_back(fmt::format("arm {} {}", p.servo1_deg, p.servo2_deg));
    arm = p;
  }
  void wait_ms(uint16_t ms) override {
    log.push_back(fmt::format("wait {}", ms));
    t_us_ += ms * 1000u;
  }
  bool running() override { return pings_left_ != 0; }

  /// Every call since the last clear, as "ping 3", "wheels 0 100 -100", "arm 90 90", "wait 200".
  std::vector<std::string> log;
  int drive[kNumWheels] = {0, 0, 0};  ///< Last wheel command.
  ArmPose arm = kArmUpright;          ///< Last arm command.

 private:
  int range_mm_[kNumSensors] = {};
  uint32_t t_us_ = 0;
  int pings_left_ = -1;  // -1: run for ever
};

/// "wheels a b c" for primitive `p` at `pct` percent of full drive.
inline std::string wheels_of(Primitive p, int pct) {
  const auto& w = kPrimitives[static_cast<int>(p)].wheel;
  return fmt::format("wheels {} {} {}", w[0] * pct, w[1] * pct, w[2] * pct);
}

/// "arm s1 s2" for the geometric pose away from sensor k (0-based).
inline std::string arm_away_from(int k) {
  return fmt::format("arm {} {}", kArmGeometric[k].servo1_deg, kArmGeometric[k].servo2_deg);
}

/// `a` followed by `b`: an expected log in parts.
inline std::vector<std::string> with(std::vector<std::string> a,
                                     const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// "ping 1" .. "ping 6".
inline std::vector<std::string> full_sweep() {
  std::vector<std::string> out;
  for (int k = 1; k <= kNumSensors; ++k) out.push_back(fmt::format("ping {}", k));
  return out;
}

}  // namespace hribench::controller

#endif  // HRIBENCH_TESTS_CONTROLLER_RANGE_BOARD_H_
