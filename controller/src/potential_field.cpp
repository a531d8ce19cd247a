#include "hribench/controller/potential_field.h"

#include "hribench/controller/sweep.h"

namespace hribench {
namespace controller {
namespace {

// Unit vector u_k of sensor k's bearing (30 + 60 k deg) in Q14 (16384 = 1).
constexpr int16_t kSensorCosQ14[kNumSensors] = {14189, 0, -14189, -14189, 0, 14189};
constexpr int16_t kSensorSinQ14[kNumSensors] = {8192, 16384, 8192, -8192, -16384, -8192};

int32_t clamp32(int32_t x, int32_t lo, int32_t hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

int32_t clamp_speed(int32_t x) {
  return clamp32(x, -kMaxPlanarSpeed, kMaxPlanarSpeed);
}

// A sum of pushes whose components are both within this, mm, counts as cancelled: no base
// motion. Two readings that push against each other (people on opposite sides) leave the
// difference of two ranges, and each range may differ between the native and FIL sides by
// up to a tie (kTieToleranceMm, sweep.h); a sum that small asks for under 5 mm/s, less than
// two drive steps above the deadband, which one side would drive and the other not.
constexpr int32_t kCancelledSumMm = 2 * kTieToleranceMm;

int32_t abs32(int32_t x) {
  return x < 0 ? -x : x;
}

// Q14 to whole units, rounded half away from zero.
int32_t from_q14(int32_t x) {
  return x >= 0 ? (x + kQ14One / 2) / kQ14One : -((-x + kQ14One / 2) / kQ14One);
}

}  // namespace

void PotentialField::begin(Board& board, const ParamValues& params) {
  influence_mm_ =
      static_cast<uint16_t>(params.value[static_cast<uint8_t>(PotentialFieldParam::kInfluenceMm)]);
  gain_pct_ =
      static_cast<uint16_t>(params.value[static_cast<uint8_t>(PotentialFieldParam::kGainPct)]);
  model_ = DriveModel();
  model_.deadband_pct =
      static_cast<uint8_t>(params.value[static_cast<uint8_t>(PotentialFieldParam::kDeadbandPct)]);
  arm_ = kArmUpright;
  for (uint8_t i = 0; i < kNumWheels; ++i) drive_[i] = 0;
  board.set_wheels(drive_);
  board.set_arm(arm_);
  board.report_state(Phase::kIdle, kNumSensors);
}

PlanarVelocity PotentialField::velocity_for(int32_t fx_mm, int32_t fy_mm, uint16_t influence_mm,
                                            uint16_t gain_pct, uint16_t top_speed_mmps) {
  // F (gain / 100) (top / influence); |F| <= 6 x 4000 mm and gain <= 1000 give
  // |F gain / 100| <= 240000, clamped to 200000 so that times a top speed <= 10000 it
  // stays under 2^31 (a speed far beyond kMaxPlanarSpeed either way)
  PlanarVelocity v;
  const int32_t influence = influence_mm > 0 ? influence_mm : 1;
  const int32_t fx = clamp32(fx_mm * static_cast<int32_t>(gain_pct) / 100, -200000, 200000);
  const int32_t fy = clamp32(fy_mm * static_cast<int32_t>(gain_pct) / 100, -200000, 200000);
  const int32_t top = top_speed_mmps > 10000 ? 10000 : top_speed_mmps;
  v.vx_mmps = static_cast<int16_t>(clamp_speed(fx * top / influence));
  v.vy_mmps = static_cast<int16_t>(clamp_speed(fy * top / influence));
  return v;
}

uint8_t PotentialField::sensor_against(int32_t fx_mm, int32_t fy_mm) {
  uint8_t best = 0;
  int32_t best_dot = 0;
  for (uint8_t k = 0; k < kNumSensors; ++k) {
    const int32_t dot = kSensorCosQ14[k] * fx_mm + kSensorSinQ14[k] * fy_mm;
    if (k == 0 || dot < best_dot) {  // strict: ties go to the lower sensor
      best = k;
      best_dot = dot;
    }
  }
  return best;
}

void PotentialField::loop(Board& board) {
  // sweep: the repulsion of every reading inside the influence distance, and the nearest
  int32_t fx_q14 = 0, fy_q14 = 0;
  uint8_t nearest = kNumSensors;
  uint16_t nearest_mm = 0;
  for (uint8_t k = 0; k < kNumSensors; ++k) {
    if (!board.running()) return;
    const uint16_t range_mm = echo_to_range_mm(board.ping_echo_us(k));
    if (range_mm == 0 || range_mm >= influence_mm_) continue;
    const int32_t push_mm = static_cast<int32_t>(influence_mm_ - range_mm);
    fx_q14 -= push_mm * kSensorCosQ14[k];
    fy_q14 -= push_mm * kSensorSinQ14[k];
    if (nearest == kNumSensors || range_mm < nearest_mm) {  // ties: the lower sensor
      nearest = k;
      nearest_mm = range_mm;
    }
  }
  if (!board.running()) return;

  // wheels: the field's velocity through the inverse kinematics
  int32_t fx_mm = from_q14(fx_q14), fy_mm = from_q14(fy_q14);
  if (abs32(fx_mm) <= kCancelledSumMm && abs32(fy_mm) <= kCancelledSumMm) {
    fx_mm = 0;
    fy_mm = 0;
  }
  int8_t drive[kNumWheels] = {0, 0, 0};
  if (nearest != kNumSensors) {
    drives_for_velocity(velocity_for(fx_mm, fy_mm, influence_mm_, gain_pct_, model_.top_speed_mmps),
                        model_, drive);
  }
  if (drive[0] != drive_[0] || drive[1] != drive_[1] || drive[2] != drive_[2]) {
    for (uint8_t i = 0; i < kNumWheels; ++i) drive_[i] = drive[i];
    board.set_wheels(drive_);
  }

  // arm: along the sum, away from the intrusions; away from the nearest reading when the
  // pushes cancel (people on opposite sides); upright with nobody inside
  ArmPose arm = kArmUpright;
  if (nearest != kNumSensors) {
    const uint8_t k = (fx_mm != 0 || fy_mm != 0) ? sensor_against(fx_mm, fy_mm) : nearest;
    arm = arm_pose_away_from(k, ArmMapping::kGeometric);
  }
  if (arm != arm_) {
    arm_ = arm;
    board.set_arm(arm_);
  }
  board.report_state(nearest == kNumSensors ? Phase::kIdle : Phase::kSensing, nearest);
}

}  // namespace controller
}  // namespace hribench
