#include "hribench/sim/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "hribench/sim/motor_model.h"
#include "hribench/sim/robot_step.h"

namespace hribench::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// One uniform double in [0, 1) from the run's stream. Written out rather than
// std::uniform_real_distribution, whose output the standard leaves to the library:
// runs must give the same bytes on every standard library.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double slew(double at, double target, double max_step) {
  return at + std::clamp(target - at, -max_step, max_step);
}

// The cosine of the arm's tilt from vertical for servo offsets a and b from upright, rad:
// the tip is L (sin b, cos b sin a, cos b cos a), and its angle from vertical is acos(z / L).
double arm_tilt_cos(double a_rad, double b_rad) {
  return std::clamp(std::cos(b_rad) * std::cos(a_rad), -1.0, 1.0);
}

// The arm tip in the body frame for servo angles in degrees, with the tilt limit
// `limit_rad` (PlatformSpec::max_tilt_rad) and an arm of `length_m`: arm_tip_body_m's
// work. Any cosine of the tilt at or above `upright_cos` stands for a tilt within the
// limit, so acos is skipped; 2 (above every cosine) takes acos always.
Vec2 tip_body_m(double servo1_deg, double servo2_deg, double limit_rad, double upright_cos,
                double length_m) {
  double a = (90.0 - servo1_deg) * kDegToRad, b = (90.0 - servo2_deg) * kDegToRad;
  const double cos_tilt = arm_tilt_cos(a, b);
  // the arm cannot tip past the footprint: scale both servo offsets back to the limit
  if (cos_tilt < upright_cos) {
    const double tilt = std::acos(cos_tilt);
    if (tilt > limit_rad) {
      const double f = limit_rad / tilt;
      a *= f;
      b *= f;
    }
  }
  return {length_m * std::sin(b), length_m * std::cos(b) * std::sin(a)};
}

// A cosine c0 whose every value at or above it has an acos within `limit_rad` to the bit;
// 2 when none is safe. The exact arccosine falls as its argument rises and glibc's acos is
// within an ulp of it, so c0 is taken where acos is below the limit by far more than that
// (a billionth of it): only tilts that near the limit still take acos.
double upright_cos(double limit_rad) {
  const double c0 = std::cos(limit_rad * (1.0 - 1e-9));
  return c0 <= 1.0 && std::acos(c0) <= limit_rad * (1.0 - 1e-10) ? c0 : 2.0;
}

// First-order lag of one wheel toward its commanded speed: spin-up lag when the wheel
// must speed up in the commanded sense, spin-down lag otherwise (slowing, stopping,
// reversing through zero). Updates v and returns its exact mean over the step, so the
// pose integral of a pure primitive is exact whatever the step. The decay is taken from
// `memo` when it holds this dt and tau (the same bits: exp of the same argument).
double lag(double& v, double target, double dt_s, const PlatformSpec& p, WorldState::Memo& memo) {
  const bool speeding_up =
      (target > 0.0 && v >= 0.0 && target > v) || (target < 0.0 && v <= 0.0 && target < v);
  const double tau_s = speeding_up ? p.spin_up_tau_s : p.spin_down_tau_s;
  if (tau_s <= 0.0) {
    v = target;
    return target;
  }
  if (memo.lag_dt_s != dt_s || memo.lag_tau_s != tau_s) {
    memo.lag_dt_s = dt_s;
    memo.lag_tau_s = tau_s;
    memo.lag_decay = std::exp(-dt_s / tau_s);
  }
  const double decay = memo.lag_decay;
  const double mean = target + (v - target) * tau_s * (1.0 - decay) / dt_s;
  v = target + (v - target) * decay;
  // snap once within a nanometre per second, so an idle wheel costs no exp()
  if (std::abs(v - target) < 1e-9) v = target;
  return mean;
}

}  // namespace

Vec2 to_world(const WorldState& s, double heading_rad, const Vec2& v) {
  WorldState::Memo& m = s.memo;
  if (m.heading_rad != heading_rad) {
    m.heading_rad = heading_rad;
    m.cos_heading = std::cos(heading_rad);
    m.sin_heading = std::sin(heading_rad);
  }
  return {m.cos_heading * v.x() - m.sin_heading * v.y(),
          m.sin_heading * v.x() + m.cos_heading * v.y()};
}

void step(const WorldModel& model, WorldState& s, int64_t dt_us) {
  step_robot(model, s, dt_us);
  // people (people.cpp)
  s.t_us += dt_us;
  step_people(model, s, dt_us);
}

void step_robot(const WorldModel& model, WorldState& s, int64_t dt_us) {
  const double dt_s = static_cast<double>(dt_us) * 1e-6;
  const PlatformSpec& p = model.platform;

  // a healthy base commanded to stand that stands (most steps): every wheel's target is
  // +0 (a zero drive is within any deadband of at least 0), so the motors and the pose
  // below would leave the state as it is
  if (!s.faults.any && s.drive[0] == 0 && s.drive[1] == 0 && s.drive[2] == 0 &&
      s.wheel_mps[0] == 0.0 && s.wheel_mps[1] == 0.0 && s.wheel_mps[2] == 0.0 &&
      p.motor_deadband_pct >= 0.0) {
    s.blocked = false;
    slew_servos(model, s, s.servo1_deg, s.servo2_deg, dt_us);
    return;
  }

  // motors
  const WheelSpeeds& targets_mps = wheel_targets_mps(model, s);
  WheelSpeeds mean_mps = s.wheel_mps;
  for (int i = 0; i < controller::kNumWheels; ++i) {
    double target = targets_mps[i];
    if (s.faults.any) {
      target *= s.faults.drive_gain[i];
      // a locked wheel stands; a free one is set from the base's motion below
      if (s.faults.wheel[i] != ActuatorFaults::Wheel::kDriven) target = s.wheel_mps[i] = 0.0;
    }
    if (s.wheel_mps[i] != target) mean_mps[i] = lag(s.wheel_mps[i], target, dt_s, p, s.memo);
  }
  if (s.faults.any) {
    // a locked wheel's rollers still let it slide sideways, so it only holds its own
    // direction to zero speed (v_i = 0); a free wheel imposes nothing and turns with the
    // base (docs/faults.md)
    std::array<bool, controller::kNumWheels> driven{};
    bool any_free = false;
    for (int i = 0; i < controller::kNumWheels; ++i) {
      driven[i] = s.faults.wheel[i] != ActuatorFaults::Wheel::kFree;
      if (s.faults.wheel[i] == ActuatorFaults::Wheel::kLocked) mean_mps[i] = 0.0;
      any_free = any_free || !driven[i];
    }
    if (any_free) {
      const WheelSpeeds rolled =
          wheel_speeds(constrained_twist(mean_mps, driven, p.wheel_radius_m), p.wheel_radius_m);
      for (int i = 0; i < controller::kNumWheels; ++i) {
        if (!driven[i]) mean_mps[i] = s.wheel_mps[i] = rolled[i];
      }
    }
  }

  // base pose: midpoint heading, so a turning base follows its arc to second order
  if (!mean_mps.isZero()) {
    const Twist twist = body_twist(mean_mps, p.wheel_radius_m);
    const double mid_heading = s.heading_rad + 0.5 * twist[2] * dt_s;
    const Vec2 next = s.position + to_world(s, mid_heading, {twist[0], twist[1]}) * dt_s;
    // an empty room (most scenarios) makes no call
    s.blocked = !model.obstacles.empty() && touches_obstacle(model, next);
    if (!s.blocked && !robot_presses_person(model, s, next)) {
      // obstacles and people stop the base where it is; it never enters one
      s.travel_m += (next - s.position).norm();
      s.position = next;
    }
    s.heading_rad = wrap_angle_rad(s.heading_rad + twist[2] * dt_s);
  } else {
    s.blocked = false;
  }

  slew_servos(model, s, s.servo1_deg, s.servo2_deg, dt_us);
}

const WheelSpeeds& wheel_targets_mps(const WorldModel& model, const WorldState& state) {
  WorldState::Memo& m = state.memo;
  // three bytes compared one by one: std::array's != is a call to memcmp here
  static_assert(controller::kNumWheels == 3);
  const auto& drive = state.drive;
  if (m.targets_drive[0] != drive[0] || m.targets_drive[1] != drive[1] ||
      m.targets_drive[2] != drive[2]) {
    m.targets_drive = state.drive;
    const PlatformSpec& p = model.platform;
    const double full_mps = wheel_speed_for_top_speed(p.top_speed_mps);
    for (int i = 0; i < controller::kNumWheels; ++i) {
      m.targets_mps[i] = wheel_target_mps(state.drive[i], full_mps, p.motor_deadband_pct);
    }
  }
  return m.targets_mps;
}

void slew_servos(const WorldModel& model, const WorldState& s, double& servo1_deg,
                 double& servo2_deg, int64_t dt_us) {
  // servos at their commands (most steps) stay: slew would add +0 to each angle, which no
  // angle here is -0 for (they start at 90 and come from whole-degree commands)
  if (!s.faults.any && servo1_deg == s.servo1_cmd_deg && servo2_deg == s.servo2_cmd_deg) return;
  const double dt_s = static_cast<double>(dt_us) * 1e-6;
  const PlatformSpec& p = model.platform;
  const double servo_step_deg = p.servo_speed_dps * dt_s;
  if (!s.faults.any) {
    servo1_deg = slew(servo1_deg, s.servo1_cmd_deg, servo_step_deg);
    servo2_deg = slew(servo2_deg, s.servo2_cmd_deg, servo_step_deg);
  } else {
    // a jammed servo holds its angle; a slow one slews at its own rate
    double* at[2] = {&servo1_deg, &servo2_deg};
    const double cmd[2] = {s.servo1_cmd_deg, s.servo2_cmd_deg};
    for (int j = 0; j < 2; ++j) {
      if (s.faults.servo_jammed[j]) continue;
      const double dps = s.faults.servo_speed_dps[j];
      *at[j] = slew(*at[j], cmd[j], dps > 0.0 ? dps * dt_s : servo_step_deg);
    }
  }
}

WorldState make_state(const WorldModel& model, uint64_t seed) {
  WorldState s;
  s.position = model.robot_start;
  s.heading_rad = model.robot_heading_rad;
  s.rng.seed(seed);
  init_people(model, s);
  return s;
}

void advance(const WorldModel& model, WorldState& state, int64_t dt_us) {
  const int64_t max_us = std::max<int64_t>(1, std::llround(model.max_step_s * 1e6));
  while (dt_us > 0) {
    const int64_t h = std::min(dt_us, max_us);
    step(model, state, h);
    dt_us -= h;
  }
}

double arm_tilt_rad(double servo1_deg, double servo2_deg) {
  return std::acos(arm_tilt_cos((90.0 - servo1_deg) * kDegToRad, (90.0 - servo2_deg) * kDegToRad));
}

namespace {

// The memo's arm tip, body frame, and its reach, for the servos of `state`.
const WorldState::Memo& arm_memo(const WorldModel& model, const WorldState& state) {
  WorldState::Memo& m = state.memo;
  if (m.servo1_deg != state.servo1_deg || m.servo2_deg != state.servo2_deg) {
    m.servo1_deg = state.servo1_deg;
    m.servo2_deg = state.servo2_deg;
    m.tip_body_m = arm_tip_body_m(model, state.servo1_deg, state.servo2_deg);
    m.tip_reach_m = m.tip_body_m.norm();
  }
  return m;
}

}  // namespace

Vec2 arm_tip(const WorldModel& model, const WorldState& state) {
  return arm_tip(model, state, state.position, state.heading_rad);
}

Vec2 arm_tip(const WorldModel& model, const WorldState& state, const Vec2& position_m,
             double heading_rad) {
  return position_m + to_world(state, heading_rad, arm_memo(model, state).tip_body_m);
}

double arm_reach_m(const WorldModel& model, const WorldState& state) {
  return arm_memo(model, state).tip_reach_m;
}

Vec2 arm_tip_body_m(const WorldModel& model, double servo1_deg, double servo2_deg) {
  const PlatformSpec& p = model.platform;
  // max_tilt_rad's asin and the acos bound once per platform rather than per pose: a memo
  // keyed by the two lengths the limit comes from, one per thread, so the result is the
  // same whoever called before
  struct TiltMemo {
    double footprint_m = NAN, arm_m = NAN, limit_rad = 0.0, upright_cos = 2.0;
  };
  thread_local TiltMemo memo;
  if (memo.footprint_m != p.footprint_radius_m || memo.arm_m != p.arm_length_m) {
    memo.footprint_m = p.footprint_radius_m;
    memo.arm_m = p.arm_length_m;
    memo.limit_rad = p.max_tilt_rad();
    memo.upright_cos = upright_cos(memo.limit_rad);
  }
  return tip_body_m(servo1_deg, servo2_deg, memo.limit_rad, memo.upright_cos, p.arm_length_m);
}

namespace {

namespace {

// Sensor k's beam and its directions (through the memo), its bearing worked out once: ping
// needs both, and looking each up apart did the bearing and the memo's test twice a ping.
struct SensorBeam {
  Beam beam;
  const BeamDirections& dirs;  ///< state.memo.beam[k]: valid until the memo is next written.
};

SensorBeam sensor_beam_and_directions(const WorldModel& model, const WorldState& state, int k) {
  WorldState::Memo& m = state.memo;
  const double bearing = controller::kSensorBearingDeg[k] * kDegToRad + state.heading_rad;
  const double half = 0.5 * model.sonar.cone_deg * kDegToRad;
  if (m.beam_bearing_rad[k] != bearing || m.beam_half_rad[k] != half) {
    m.beam_bearing_rad[k] = bearing;
    m.beam_half_rad[k] = half;
    m.beam[k] = beam_directions(Beam{{0.0, 0.0}, bearing, half});
  }
  return {{state.position + model.sonar.ring_radius_m * m.beam[k].axis, bearing, half}, m.beam[k]};
}

}  // namespace

}  // namespace

Beam sensor_beam(const WorldModel& model, const WorldState& state, int k) {
  return sensor_beam_and_directions(model, state, k).beam;
}

Ping ping(const WorldModel& model, WorldState& state, int k) {
  const SonarSpec& sp = model.sonar;
  const SensorBeam sb = sensor_beam_and_directions(model, state, k);
  const Beam& beam = sb.beam;
  const BeamDirections& dirs = sb.dirs;
  Ping out;
  for (size_t h = 0; h < model.humans.size(); ++h) {
    const auto r = range_to_disc(beam, dirs, state.humans[h], model.humans[h].radius_m());
    if (r && (!out.human_range_m || *r < *out.human_range_m)) out.human_range_m = r;
  }
  out.true_range_m = out.human_range_m;
  for (const Box& box : model.obstacles) {
    // every point of the box, and so its range in the cone, is at least its distance from
    // the sensor: a box farther than the nearest echo so far is passed over unclipped (the
    // 1 nm keeps the skip clear of the clipping's rounding)
    if (out.true_range_m && distance_to_box(box, beam.origin) > *out.true_range_m + 1e-9) continue;
    const auto r = range_to_box(beam, dirs, box);
    if (r && (!out.true_range_m || *r < *out.true_range_m)) out.true_range_m = r;
  }

  // imperfections: always three draws, see the header
  const double u_drop = uniform01(state.rng);
  const double u1 = uniform01(state.rng), u2 = uniform01(state.rng);

  if (out.true_range_m && *out.true_range_m <= sp.max_range_m && u_drop >= sp.dropout_prob) {
    double r = std::max(*out.true_range_m, sp.min_range_m);
    // without noise the draw would add exactly 0 (it is finite: u1 < 1), so it is skipped
    if (sp.noise_sd_m != 0.0) {
      const double gauss =
          std::sqrt(-2.0 * std::log1p(-u1)) * std::cos(2.0 * std::numbers::pi * u2);
      r += sp.noise_sd_m * gauss;
    }
    r = std::clamp(r, sp.min_range_m, sp.max_range_m);
    r = std::round(r / sp.resolution_m) * sp.resolution_m;
    out.range_m = r;
    out.echo_us = std::llround(2.0 * r / speed_of_sound_mps(sp.temperature_c) * 1e6);
  } else {
    out.echo_us = std::llround(sp.no_echo_s * 1e6);
  }
  out.duration_us = std::llround((sp.trigger_s + sp.burst_s) * 1e6) + out.echo_us;
  return out;
}

PersonFromBase person_from_base(const WorldModel& model, const WorldState& state, size_t h) {
  const Vec2 d = state.humans[h] - state.position;
  const double centre_m = d.norm();
  const double edge_m = centre_m - model.platform.base_radius_m - model.humans[h].radius_m();
  return {edge_m, centre_m > 0.0 ? Vec2(d / centre_m) : Vec2(0.0, 0.0)};
}

double clearance_m(const WorldModel& model, const WorldState& state) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t h = 0; h < model.humans.size(); ++h) {
    best = std::min(best, person_from_base(model, state, h).edge_m);
  }
  return best;
}

double clearance_m(const WorldModel& model, const WorldState& state,
                   std::span<PersonFromBase> out) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t h = 0; h < out.size(); ++h) {
    out[h] = person_from_base(model, state, h);
    best = std::min(best, out[h].edge_m);
  }
  return best;
}

double arm_clearance_m(const WorldModel& model, const WorldState& state) {
  const Vec2 tip = arm_tip(model, state);
  double best = std::numeric_limits<double>::infinity();
  for (size_t h = 0; h < model.humans.size(); ++h) {
    best = std::min(best, (state.humans[h] - tip).norm() - model.humans[h].radius_m());
  }
  return best;
}

bool touches_obstacle(const WorldModel& model, const Vec2& position) {
  const double r_m = model.platform.base_radius_m;
  // distance_to_box is the hypot of the box's gaps along x and y, so at least the larger gap
  // less hypot's rounding (under an ulp): a box farther than the radius along one axis, with
  // a margin far above that rounding, is passed over without the hypot
  const double far_m = r_m * (1.0 + 1e-9);
  for (const Box& box : model.obstacles) {
    const Vec2 gap = box_gaps_m(box, position);
    if (gap.x() > far_m || gap.y() > far_m) continue;
    if (distance_to_box(box, position) < r_m) return true;
  }
  return false;
}

}  // namespace hribench::sim
