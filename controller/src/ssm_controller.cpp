#include "hribench/controller/ssm_controller.h"

namespace hribench {
namespace controller {

namespace {

int32_t value(const ParamValues& v, SsmParam id) {
  return v.value[static_cast<uint8_t>(id)];
}

uint8_t plus(uint8_t sensor, uint8_t steps) {
  return static_cast<uint8_t>((sensor + steps) % kNumSensors);
}

uint16_t capped(uint16_t range_mm) {
  return range_mm < kFleeFreeRangeMm ? range_mm : kFleeFreeRangeMm;
}

}  // namespace

uint32_t ssm_separation_mm(const ParamValues& v, uint16_t range_mm, uint16_t v_r_mmps,
                           uint32_t t_r_ms) {
  const uint32_t t_s_ms = static_cast<uint32_t>(value(v, SsmParam::kStoppingTimeMs));
  const uint32_t t_ms = t_r_ms + t_s_ms;
  const uint32_t v_h = static_cast<uint32_t>(value(v, SsmParam::kHumanSpeedMmps));
  // S_h + S_r + S_s = v_h (T_r + T_s) + v_r T_r + v_r T_s, mm/s * ms / 1000 (at most
  // 5000 mm/s * 70 s = 3.5e8: fits 32 bits)
  const uint32_t motion_mm = ((v_h + v_r_mmps) * t_ms + 500u) / 1000u;
  const uint32_t z_d_mm =
      kSsmResolutionMm + (static_cast<uint32_t>(range_mm) * kSsmConeTanMilli + 500u) / 1000u;
  return motion_mm + static_cast<uint32_t>(value(v, SsmParam::kIntrusionDistanceMm)) + z_d_mm +
         static_cast<uint32_t>(value(v, SsmParam::kPositionUncertaintyMm));
}

uint8_t ssm_speed_pct(int32_t margin_mm, uint16_t slow_band_mm) {
  if (margin_mm <= 0) return 100;
  if (margin_mm >= slow_band_mm) return 0;
  // round up, and never under the least speed: a margin just inside the band moves the
  // base briskly enough to leave the band's edge within a pass (kSsmLeastSpeedPct)
  const int32_t band = slow_band_mm;
  const int32_t pct = (100 * (band - margin_mm) + band - 1) / band;
  return static_cast<uint8_t>(pct < kSsmLeastSpeedPct ? kSsmLeastSpeedPct : pct);
}

uint8_t ssm_flee_sensor(const SweepRanges& s, uint8_t nearest) {
  const uint8_t order[3] = {plus(nearest, 3), plus(nearest, 2), plus(nearest, 4)};
  uint8_t best = order[0];
  for (uint8_t i = 1; i < 3; ++i) {
    // strictly freer by more than the tie tolerance, or the earlier one stays
    if (capped(s.range_mm[order[i]]) > capped(s.range_mm[best]) + kTieToleranceMm) {
      best = order[i];
    }
  }
  return best;
}

uint8_t ssm_drive_pct(uint8_t speed_pct, uint8_t deadband_pct) {
  if (speed_pct == 0) return 0;
  const uint16_t d = deadband_pct > 90 ? 90 : deadband_pct;
  const uint16_t s = speed_pct > 100 ? 100 : speed_pct;
  const uint16_t above = static_cast<uint16_t>(((100u - d) * s + 50u) / 100u);
  return static_cast<uint8_t>(d + (above > 0 ? above : 1u));
}

void SpeedSeparation::begin(Board& board, const ParamValues& params) {
  params_ = params;
  last_pass_us_ = 0;
  speed_pct_ = 0;
  toward_ = 0;
  arm_ = kArmUpright;
  for (uint8_t i = 0; i < kNumWheels; ++i) drive_[i] = 0;
  board.set_wheels(drive_);
  board.set_arm(arm_);
  board.report_state(Phase::kIdle, kNumSensors);
}

void SpeedSeparation::loop(Board& board) {
  pass_start_us_ = board.now_us();
  SweepRanges s;
  sweep_all(board, &s);
  if (!board.running()) return;
  const uint8_t k = nearest_sensor(s);
  const uint16_t d_mm = s.range_mm[k];

  // T_r: the last whole pass (a person who came in just after their sensor was pinged is
  // seen a pass later), or this one's sweep if it is longer already. Not the longest pass
  // of the run: that maximum would keep for good one pass that one side alone made longer
  // (a far wall at the edge of a cone heard on one side, a 38 ms no-echo on the other)
  uint32_t t_r_us = board.now_us() - pass_start_us_;
  if (last_pass_us_ > t_r_us) t_r_us = last_pass_us_;
  const uint32_t t_r_ms =
      (t_r_us + 500u) / 1000u + static_cast<uint32_t>(value(params_, SsmParam::kAddedReactionMs));

  // v_r: the commanded velocity's component toward the nearest reading, from the angle
  // between the heading (sensor toward_) and sensor k in 60 deg steps: cos 0, 60, 120, 180
  const uint32_t speed_mmps =
      static_cast<uint32_t>(value(params_, SsmParam::kTopSpeedMmps)) * speed_pct_ / 100u;
  const uint8_t steps = static_cast<uint8_t>((toward_ + kNumSensors - k) % kNumSensors);
  uint16_t v_r_mmps = 0;
  if (steps == 0) v_r_mmps = static_cast<uint16_t>(speed_mmps);
  if (steps == 1 || steps == 5) v_r_mmps = static_cast<uint16_t>(speed_mmps / 2u);

  const uint32_t s_p_mm = ssm_separation_mm(params_, d_mm, v_r_mmps, t_r_ms);
  const int32_t margin_mm = static_cast<int32_t>(d_mm) - static_cast<int32_t>(s_p_mm);
  const uint8_t speed =
      ssm_speed_pct(margin_mm, static_cast<uint16_t>(value(params_, SsmParam::kSlowBandMm)));

  // base: toward the freest sensor facing away, at the scaled speed
  // A flee already under way keeps its heading while that still faces away from the
  // nearest reading (nearest + 2, 3 or 4): a person between two cones reads about equally
  // on both, the nearest flips between them at the tie tolerance, and re-choosing every
  // pass turned the base 60 deg back and forth on a sub-mm difference the native and FIL
  // sides do not share (against-wall). The heading is chosen afresh from standing, or
  // when the nearest reading comes to lie ahead of it.
  const uint8_t ahead = static_cast<uint8_t>((toward_ + kNumSensors - k) % kNumSensors);
  const bool keep = speed_pct_ > 0 && ahead >= 2 && ahead <= 4;
  const uint8_t toward = speed == 0 || keep ? toward_ : ssm_flee_sensor(s, k);
  // over the deadband: the drive that makes the wheels turn at `speed` % of full
  const uint8_t magnitude =
      ssm_drive_pct(speed, static_cast<uint8_t>(value(params_, SsmParam::kDeadbandPct)));
  int8_t drive[kNumWheels];
  const PrimitiveRow& row = kPrimitives[static_cast<uint8_t>(kAwayFromSensor[plus(toward, 3)])];
  for (uint8_t i = 0; i < kNumWheels; ++i) {
    drive[i] = static_cast<int8_t>(row.wheel[i] * static_cast<int8_t>(magnitude));
  }
  if (drive[0] != drive_[0] || drive[1] != drive_[1] || drive[2] != drive_[2]) {
    for (uint8_t i = 0; i < kNumWheels; ++i) drive_[i] = drive[i];
    board.set_wheels(drive_);
  }
  speed_pct_ = speed;
  toward_ = toward;

  // arm: away from the nearest reading inside the stop distance, upright otherwise
  const bool inside = d_mm < static_cast<uint16_t>(value(params_, SsmParam::kStopDistanceMm));
  const ArmPose pose = inside ? arm_pose_away_from(k, ArmMapping::kGeometric) : kArmUpright;
  if (pose != arm_) {
    arm_ = pose;
    board.set_arm(arm_);
  }
  board.report_state(speed > 0 || inside ? Phase::kSensing : Phase::kIdle,
                     speed > 0 || inside ? k : kNumSensors);

  last_pass_us_ = board.now_us() - pass_start_us_;
}

}  // namespace controller
}  // namespace hribench
