// A potential-field reaction (Khatib 1986's repulsive field, reduced to what six sonars
// give): every reading inside an influence distance pushes the base away from its sensor,
// harder the closer it is; the pushes are summed, the sum becomes a planar velocity, and
// the inverse kinematics (inverse_kinematics.h) turns that into three continuous wheel
// drives. The arm tilts along the sum, away from the intrusions. docs/algorithms.md,
// "potential-field".
//
// Each loop pass sweeps all six sensors, then acts once on the whole sweep:
//   push_k = influence - range_k          for a reading below the influence distance
//   F      = sum_k push_k (-u_k)          u_k the unit vector of sensor k's bearing
//   v      = F (gain / 100) (top speed / influence)
// so one reading at the sensor's face (push = influence) asks for gain/100 times the top
// speed. The wheels cap the speed: the inverse kinematics scales v down until the fastest
// wheel is at full drive (top speed along a Table I primitive, sqrt3/2 of it midway). With
// nothing inside the influence distance the wheels stop and the arm stands upright.
// Integer arithmetic throughout, so the Mega and the host agree bit for bit.
#ifndef HRIBENCH_CONTROLLER_POTENTIAL_FIELD_H_
#define HRIBENCH_CONTROLLER_POTENTIAL_FIELD_H_

#include <stdint.h>

#include "hribench/controller/algorithm.h"
#include "hribench/controller/inverse_kinematics.h"

namespace hribench {
namespace controller {

/// The potential field's parameters: X(id, name, unit, default, min, max, choices,
/// description).
#define HRIBENCH_POTENTIAL_FIELD_PARAMS(X)                                                 \
  X(kInfluenceMm, "influence_mm", "mm", 800, 100, 4000, nullptr,                           \
    "readings below it push the base away, linearly harder the closer (an assumption: "    \
    "the paper's 50 cm plus the 30 cm a walker at 1.2 m/s covers in a quarter second)")    \
  X(kGainPct, "gain_pct", "%", 200, 1, 1000, nullptr,                                      \
    "speed asked by one reading at the sensor's face, percent of the top speed (200: the " \
    "wheels' full speed from half the influence distance in)")                             \
  X(kDeadbandPct, "deadband_pct", "%", 20, 0, 90, nullptr,                                 \
    "motor deadband the drives step over; set it to the scenario's "                       \
    "platform.motor_deadband_pct (default the same 20 %)")
HRIBENCH_DECLARE_PARAMS(PotentialFieldParam, kPotentialFieldParams, HRIBENCH_POTENTIAL_FIELD_PARAMS)

/// The potential-field algorithm (registered as "potential-field").
class PotentialField final : public Algorithm {
 public:
  void begin(Board& board, const ParamValues& params) override;
  void loop(Board& board) override;
  /// The declared parameters (kPotentialFieldParams).
  static ParamTable param_table() { return kPotentialFieldParams; }
  /// Their names, units and descriptions.
  static const ParamText* param_text() { return kPotentialFieldParamsText; }
  /// Its arithmetic on the Mega (algorithm_costs.h), measured in FIL
  /// (tests/fil/fil_costs_test.cpp, docs/timing.md "What an algorithm's arithmetic
  /// costs"): the field's velocity (four divisions) and the inverse kinematics (seven),
  /// then the arm's direction against the sum (six dot products), all skipped in a pass
  /// with no reading inside influence_mm.
  static AlgorithmCosts mega_costs(const ParamValues& params) {
    AlgorithmCosts c;
    // fitted against FirmwareCosts' ping finishes of 232 / 274 us (fil_costs_test,
    // standing-person and paper-s1; mean left, spread): after an echo 130 pings, -0.3 us,
    // sd 6 us (11 us more than the other algorithms' echo: its reading against the
    // influence distance); ping to set_wheels 89 passes, +0.6 us, sd 20 us; ping to
    // report_state 48 passes, +4.4 us, sd 25 us
    c.echo_us = 11;
    c.decide_wheels_us = 610;
    c.decide_arm_us = 670;
    c.decide_state_us = 698;
    c.then_us = 65;
    const uint8_t influence = static_cast<uint8_t>(PotentialFieldParam::kInfluenceMm);
    if (influence < params.count) {
      c.decide_within_mm = static_cast<uint32_t>(params.value[influence]);
    }
    return c;
  }
  /// It commands continuous drives: the field's velocity through the inverse kinematics.
  static constexpr bool continuous_drive() { return true; }

  /// The velocity the field asks for a repulsion sum (fx_mm, fy_mm): the formula of this
  /// file's header, each component clamped to +-kMaxPlanarSpeed. Public for the tests.
  static PlanarVelocity velocity_for(int32_t fx_mm, int32_t fy_mm, uint16_t influence_mm,
                                     uint16_t gain_pct, uint16_t top_speed_mmps);
  /// The sensor k whose "away" arm pose tilts closest to the direction of (fx, fy): the one
  /// whose bearing points most against it (least u_k . F); ties go to the lower k.
  static uint8_t sensor_against(int32_t fx_mm, int32_t fy_mm);

 private:
  uint16_t influence_mm_ = 800;
  uint16_t gain_pct_ = 200;
  DriveModel model_;
  ArmPose arm_ = kArmUpright;
  int8_t drive_[kNumWheels] = {0, 0, 0};
};

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_POTENTIAL_FIELD_H_
