// ssm: speed and separation monitoring (ISO/TS 15066 clause 5.5.4) as a controller.
//
// Each pass sweeps all six sensors and takes the nearest reading d (ties: sweep.h). From
// it and from the speed the robot itself commanded it computes the protective separation
// distance, in integer mm as the Mega has no FPU,
//
//     S_p = v_h (T_r + T_s) + v_r (T_r + T_s) + C + Z_d + Z_r
//
// with T_r the last loop pass measured, or this pass's sweep when longer (plus
// added_reaction_ms), T_s the stopping
// time, v_r the commanded speed's component toward the nearest reading (>= 0), Z_d the
// sonar's 3 mm plus d tan 15 deg (the lateral uncertainty of a 30 deg cone), C and Z_r
// declared. The terms follow docs/ssm.md, where the bench computes the same S_p on ground
// truth. With margin m = d - S_p the base flees at full drive when m <= 0, not at all when
// m >= slow_band_mm, and in between at a speed scaled linearly (100 (band - m) / band %,
// but never under kSsmLeastSpeedPct), commanded over the motor deadband (deadband_pct:
// D + (100 - D) speed / 100).
//
// It flees toward the freest of the three sensors facing away from the nearest reading
// (straight away, and the two at 120 deg from it), ranges capped at kFleeFreeRangeMm, so a
// person standing in front of a wall does not pin the robot against it: the wall behind
// reads short and the robot leaves sideways. The arm tilts away from the nearest reading
// while it is inside stop_distance_mm and is upright otherwise. No holds: the loop never
// waits, so T_r stays at a bare sweep of six pings.
#ifndef HRIBENCH_CONTROLLER_SSM_CONTROLLER_H_
#define HRIBENCH_CONTROLLER_SSM_CONTROLLER_H_

#include <stdint.h>

#include "hribench/controller/algorithm.h"
#include "hribench/controller/sweep.h"

namespace hribench {
namespace controller {

/// ssm's parameters. Defaults of docs/ssm.md where a term exists there (v_h 1.6 m/s,
/// T_s 0, C 0, Z_r 0); the robot's top speed is the paper platform's 0.2045 m/s rounded
/// to the nearest mm/s (205, as DriveModel::top_speed_mmps of inverse_kinematics.h).
#define HRIBENCH_SSM_PARAMS(X)                                                             \
  X(kHumanSpeedMmps, "human_speed_mmps", "mm/s", 1600, 0, 5000, nullptr,                   \
    "v_h, the person's assumed approach speed (ISO 13855's 1600 mm/s, docs/ssm.md)")       \
  X(kTopSpeedMmps, "top_speed_mmps", "mm/s", 205, 1, 2000, nullptr,                        \
    "the base's speed at full drive, for v_r (paper platform: 0.2045 m/s)")                \
  X(kStopDistanceMm, "stop_distance_mm", "mm", 500, 20, 4000, nullptr,                     \
    "a nearest reading below it tilts the arm away (the paper's safe distance)")           \
  X(kSlowBandMm, "slow_band_mm", "mm", 300, 10, 4000, nullptr,                             \
    "margin above S_p over which the flee speed falls from 100% to the least 20%")         \
  X(kAddedReactionMs, "added_reaction_ms", "ms", 0, 0, 10000, nullptr,                     \
    "added to the measured loop period in T_r (docs/ssm.md ssm.added_reaction_time_s)")    \
  X(kStoppingTimeMs, "stopping_time_ms", "ms", 0, 0, 10000, nullptr,                       \
    "T_s, the base's stopping time (the L293D brakes at once: 0)")                         \
  X(kIntrusionDistanceMm, "intrusion_distance_mm", "mm", 0, 0, 2000, nullptr,              \
    "C, the intrusion distance (ISO 13855 reach allowance 850 mm; docs/ssm.md uses 0)")    \
  X(kPositionUncertaintyMm, "position_uncertainty_mm", "mm", 0, 0, 1000, nullptr,          \
    "Z_r, the robot's position uncertainty (0: the sonars measure from the robot itself)") \
  X(kDeadbandPct, "deadband_pct", "%", 20, 0, 90, nullptr,                                 \
    "motor deadband the flee drive steps over; set it to the scenario's "                  \
    "platform.motor_deadband_pct (default the same 20 %)")
HRIBENCH_DECLARE_PARAMS(SsmParam, kSsmParams, HRIBENCH_SSM_PARAMS)

/// Sonar resolution in Z_d, mm (the HC-SR04 model's 3 mm steps, docs/platform.md).
constexpr uint16_t kSsmResolutionMm = 3;
/// tan(15 deg) in thousandths: the lateral uncertainty of a 30 deg cone per mm of range.
constexpr uint16_t kSsmConeTanMilli = 268;
/// Ranges beyond this count as equally free when choosing where to flee, mm: straight
/// away wins unless it reads shorter than this and a side reads longer.
constexpr uint16_t kFleeFreeRangeMm = 1000;

/// S_p in mm for a nearest range `range_mm`, the robot's speed toward it `v_r_mmps` and a
/// reaction time `t_r_ms`, with the terms of `v` (resolved kSsmParams values).
uint32_t ssm_separation_mm(const ParamValues& v, uint16_t range_mm, uint16_t v_r_mmps,
                           uint32_t t_r_ms);

/// The slowest flee, percent of full speed: inside the slow band the speed never falls
/// under it, so the base's drive steps from 0 straight to this speed at the band's edge.
///
/// Why a least speed. Over the motor deadband any speed above 0 is a drive above D, so the
/// drive must jump from 0 to over D somewhere; the rule is where and how fast the robot
/// leaves that edge. The native and FIL sides read ranges up to a tie apart
/// (kTieToleranceMm, sweep.h), so near the edge one side may flee while the other stands,
/// for as long as the robot takes to cross that difference of margin. A fleeing robot's
/// margin grows at (1 - tan 15 deg) of its speed (Z_d grows with d), and with a speed that
/// falls linearly to 0 at the edge the last few mm took seconds: ssm crawled toward the
/// edge at 1 %, and the two sides stopped seconds apart (against-wall: a third of the run
/// off by one drive of 21 against 0). At 20 % of the 205 mm/s top speed the margin grows
/// by 30 mm/s, so the 5 mm of a tie are crossed in about 0.17 s, one loop pass: the two
/// sides stop at most a pass apart. Once stopped, the margin stays at or over the band
/// unless the person comes nearer, so the edge is not crossed back and forth. A step from
/// standing to 41 mm/s is well inside what the motors do anyway (full drive is a step to
/// 205 mm/s).
constexpr uint8_t kSsmLeastSpeedPct = 20;

/// Flee speed in percent of full for a margin (d - S_p, mm) and a slow band, mm: 100 for
/// a margin <= 0, 0 for a margin >= the band, between them ceil(100 (band - m) / band)
/// but at least kSsmLeastSpeedPct.
uint8_t ssm_speed_pct(int32_t margin_mm, uint16_t slow_band_mm);

/// The wheel drive magnitude for a flee speed of `speed_pct` % of full over a motor
/// deadband of `deadband_pct` %: 0 for 0, else D + (100 - D) speed / 100 rounded, the
/// inverse of the motor model's linear region (docs/platform.md), at least D + 1 so that
/// any flee turns the wheels; 100 for 100.
uint8_t ssm_drive_pct(uint8_t speed_pct, uint8_t deadband_pct);

/// The sensor to flee toward when `nearest` reads nearest: the freest of nearest+3,
/// nearest+2, nearest+4 (mod 6; ranges capped at kFleeFreeRangeMm; a tie within
/// kTieToleranceMm goes to the earlier in that order).
uint8_t ssm_flee_sensor(const SweepRanges& s, uint8_t nearest);

/// Speed and separation monitoring with a variable-speed base.
class SpeedSeparation final : public Algorithm {
 public:
  void begin(Board& board, const ParamValues& params) override;
  void loop(Board& board) override;

  /// The declared parameters (kSsmParams).
  static ParamTable param_table() { return kSsmParams; }
  /// Their names, units and descriptions.
  static const ParamText* param_text() { return kSsmParamsText; }
  /// Its arithmetic on the Mega (algorithm_costs.h), measured in FIL
  /// (tests/fil/fil_costs_test.cpp, docs/timing.md "What an algorithm's arithmetic
  /// costs"): its 32-bit S_p (three multiplications, four divisions), the speed's division
  /// and the flee direction; the clock reads for T_r at the pass's start and end.
  static AlgorithmCosts mega_costs(const ParamValues& /*params*/) {
    AlgorithmCosts c;
    c.pass_start_us = 25;
    // fitted against FirmwareCosts' ping finishes of 232 / 274 us (fil_costs_test,
    // standing-person and paper-s1; mean left, spread of the passes): ping to set_wheels
    // 76 passes, -0.2 us, sd 19 us; ping to report_state 60 passes, +0.2 us, sd 29 us
    // (whether the pass works out a flee direction)
    c.decide_wheels_us = 275;
    c.decide_arm_us = 275;
    c.decide_state_us = 255;
    c.pass_end_us = 21;
    return c;
  }
  /// It commands continuous drives: a speed scaled to the margin.
  static constexpr bool continuous_drive() { return true; }

 private:
  ParamValues params_;
  uint32_t pass_start_us_ = 0;
  uint32_t last_pass_us_ = 0;  ///< The last whole loop pass, us: T_r.
  uint8_t speed_pct_ = 0;      ///< Commanded flee speed, % of full.
  uint8_t toward_ = 0;         ///< The sensor the base drives toward while speed_pct_ > 0.
  ArmPose arm_ = kArmUpright;
  int8_t drive_[kNumWheels] = {0, 0, 0};
};

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_SSM_CONTROLLER_H_
