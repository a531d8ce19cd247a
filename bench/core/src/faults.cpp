#include "hribench/core/faults.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <fmt/format.h>

namespace hribench::core {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

int64_t to_us(double s) {
  // infinite ends stay beyond every run (a run is at most an hour)
  if (s >= 1e12) return std::numeric_limits<int64_t>::max();
  return std::llround(s * 1e6);
}

// The same uniform draw as sim::ping's: 53 bits of one 64-bit output.
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Sets p to what the module reports for a target at range_m (nullopt: no echo): clamped to
// the module's range, quantised, and the echo and ping durations that go with it.
void report(const sim::SonarSpec& sp, std::optional<double> range_m, sim::Ping& p) {
  if (range_m && *range_m <= sp.max_range_m) {
    double r = std::clamp(*range_m, sp.min_range_m, sp.max_range_m);
    r = std::round(r / sp.resolution_m) * sp.resolution_m;
    p.range_m = r;
    p.echo_us = std::llround(2.0 * r / sim::speed_of_sound_mps(sp.temperature_c) * 1e6);
  } else {
    p.range_m.reset();
    p.echo_us = std::llround(sp.no_echo_s * 1e6);
  }
  p.duration_us = std::llround((sp.trigger_s + sp.burst_s) * 1e6) + p.echo_us;
}

// The range sensor k would read if the people whose echo reaches it at a grazing angle
// returned nothing: the nearest of the obstacles and the other people, without noise.
std::optional<double> range_without_grazing(const sim::WorldModel& model,
                                            const sim::WorldState& state, int k,
                                            double grazing_rad) {
  const sim::Beam beam = sim::sensor_beam(model, state, k);
  const sim::Vec2 axis = sim::unit(beam.heading_rad);
  std::optional<double> best;
  auto keep = [&](std::optional<double> r) {
    if (r && (!best || *r < *best)) best = r;
  };
  for (size_t h = 0; h < model.humans.size(); ++h) {
    const sim::Vec2 c = state.humans[h];
    const double radius = model.humans[h].radius_m();
    const std::optional<double> r = sim::range_to_disc(beam, c, radius);
    if (!r) continue;
    // the echo comes from the disc's point nearest the sensor inside the cone: on the line
    // to the centre (normal incidence) when the centre's direction is in the cone, else
    // where the cone's edge ray enters the disc
    const sim::Vec2 w = c - beam.origin;
    const double d = w.norm();
    double incidence_rad = 0.0;
    if (d > radius && w.dot(axis) < d * std::cos(beam.half_angle_rad)) {
      const double side = axis.x() * w.y() - axis.y() * w.x() > 0.0 ? 1.0 : -1.0;
      const sim::Vec2 e = sim::unit(beam.heading_rad + side * beam.half_angle_rad);
      const sim::Vec2 hit = beam.origin + *r * e;
      const sim::Vec2 normal = (hit - c) / radius;
      incidence_rad = std::acos(std::clamp(-normal.dot(e), -1.0, 1.0));
    }
    if (incidence_rad <= grazing_rad) keep(r);
  }
  for (const sim::Box& box : model.obstacles) keep(sim::range_to_box(beam, box));
  return best;
}

}  // namespace

bool FaultSpec::active_at(int64_t t_us) const {
  if (target == FaultTarget::kMcu) {
    const int64_t at_us = to_us(at_s);
    if (type == FaultType::kReset) return t_us == at_us;
    return t_us >= at_us && t_us < at_us + std::llround(for_ms * 1e3);
  }
  return t_us >= to_us(from_s) && t_us < to_us(until_s);
}

std::string FaultSpec::name() const {
  std::string who = fault_target_name(target);
  if (target == FaultTarget::kSonar || target == FaultTarget::kMotor ||
      target == FaultTarget::kServo) {
    who += index < 0 ? "[*]" : fmt::format("[{}]", index + 1);
  }
  return who + "." + fault_type_name(type);
}

bool FaultSpec::draws_per_ping() const {
  return target == FaultTarget::kSonar &&
         (type == FaultType::kIntermittent || type == FaultType::kGhost ||
          type == FaultType::kCrosstalk || type == FaultType::kSpecular);
}

const char* fault_target_name(FaultTarget target) {
  switch (target) {
    case FaultTarget::kSonar:
      return "sonar";
    case FaultTarget::kMotor:
      return "motor";
    case FaultTarget::kServo:
      return "servo";
    case FaultTarget::kMcu:
      return "mcu";
    case FaultTarget::kSerial:
      return "serial";
  }
  return "?";
}

const char* fault_type_name(FaultType type) {
  switch (type) {
    case FaultType::kOff:
      return "off";
    case FaultType::kStuck:
      return "stuck";
    case FaultType::kMaxRange:
      return "max-range";
    case FaultType::kBias:
      return "bias";
    case FaultType::kIntermittent:
      return "intermittent";
    case FaultType::kGhost:
      return "ghost";
    case FaultType::kCrosstalk:
      return "crosstalk";
    case FaultType::kSpecular:
      return "specular";
    case FaultType::kStall:
      return "stall";
    case FaultType::kWeak:
      return "weak";
    case FaultType::kReversed:
      return "reversed";
    case FaultType::kJam:
      return "jam";
    case FaultType::kSlow:
      return "slow";
    case FaultType::kReset:
      return "reset";
    case FaultType::kLoss:
      return "loss";
    case FaultType::kDelay:
      return "delay";
  }
  return "?";
}

FaultState::FaultState(std::vector<FaultSpec> specs)
    : specs_(std::move(specs)), active_us_(specs_.size(), 0), window_us_(specs_.size(), {1, 0}) {
  last_trigger_us_.fill(std::numeric_limits<int64_t>::min());
  last_echo_us_.fill(-1);
  for (const FaultSpec& f : specs_) {
    has_actuator_ =
        has_actuator_ || f.target == FaultTarget::kMotor || f.target == FaultTarget::kServo;
  }
}

void FaultState::on_ping(const sim::WorldModel& model, sim::WorldState& state, int k, int64_t t_us,
                         sim::Ping& p) {
  if (specs_.empty()) return;
  const sim::SonarSpec& sp = model.sonar;
  // did another sensor fire within the module's recommended cycle?
  bool neighbour_recent = false;
  for (int j = 0; j < controller::kNumSensors; ++j) {
    if (j != k && last_trigger_us_[j] != std::numeric_limits<int64_t>::min() &&
        t_us - last_trigger_us_[j] < kCrosstalkWindowUs) {
      neighbour_recent = true;
    }
  }
  last_trigger_us_[k] = t_us;

  bool stuck = false;
  for (const FaultSpec& f : specs_) {
    if (f.target != FaultTarget::kSonar) continue;
    const double u = f.draws_per_ping() ? uniform01(state.rng) : 0.0;
    if ((f.index >= 0 && f.index != k) || !f.active_at(t_us)) continue;
    switch (f.type) {
      case FaultType::kOff:
        report(sp, std::nullopt, p);
        break;
      case FaultType::kStuck:
        stuck = true;
        if (last_echo_us_[k] < 0) {
          report(sp, std::nullopt, p);
        } else {
          p.range_m = last_range_m_[k];
          p.echo_us = last_echo_us_[k];
          p.duration_us = std::llround((sp.trigger_s + sp.burst_s) * 1e6) + p.echo_us;
        }
        break;
      case FaultType::kMaxRange:
        report(sp, sp.max_range_m, p);
        break;
      case FaultType::kBias:
        if (p.range_m) report(sp, f.scale * *p.range_m + f.offset_m, p);
        break;
      case FaultType::kIntermittent:
        if (u < f.prob) report(sp, std::nullopt, p);
        break;
      case FaultType::kGhost:
        // the module times the first echo: a phantom nearer than the real target wins
        if (u < f.prob && (!p.range_m || f.range_m < *p.range_m)) report(sp, f.range_m, p);
        break;
      case FaultType::kCrosstalk:
        // the stray sound arrives before the true echo: somewhere between the module's
        // minimum range and the true reading (or its maximum range), drawn from the same u
        if (neighbour_recent && u < f.prob) {
          const double far_m = p.range_m.value_or(sp.max_range_m);
          report(sp, sp.min_range_m + (u / f.prob) * (far_m - sp.min_range_m), p);
        }
        break;
      case FaultType::kSpecular:
        if (u < f.prob) {
          report(sp, range_without_grazing(model, state, k, f.grazing_deg * kDegToRad), p);
        }
        break;
      default:
        break;
    }
  }
  if (!stuck) {
    last_range_m_[k] = p.range_m;
    last_echo_us_[k] = p.echo_us;
  }
}

void FaultState::apply_actuators(sim::WorldState& state) const {
  using Wheel = sim::ActuatorFaults::Wheel;
  sim::ActuatorFaults a;
  for (const FaultSpec& f : specs_) {
    if (!f.active_at(state.t_us)) continue;
    if (f.target == FaultTarget::kMotor) {
      a.any = true;
      switch (f.type) {
        case FaultType::kOff:
          a.wheel[f.index] = Wheel::kFree;
          break;
        case FaultType::kStall:
          a.wheel[f.index] = Wheel::kLocked;
          break;
        case FaultType::kWeak:
          a.drive_gain[f.index] *= f.factor;
          break;
        case FaultType::kReversed:
          a.drive_gain[f.index] *= -1.0;
          break;
        default:
          break;
      }
    } else if (f.target == FaultTarget::kServo) {
      a.any = true;
      if (f.type == FaultType::kJam) a.servo_jammed[f.index] = true;
      if (f.type == FaultType::kSlow) a.servo_speed_dps[f.index] = f.deg_per_s;
    }
  }
  state.faults = a;
}

void FaultState::set_window_us(size_t i, int64_t from_us, int64_t until_us) {
  window_us_[i] = {from_us, until_us};
}

bool FaultState::in_force(size_t i, int64_t t_us) const {
  const auto& [from_us, until_us] = window_us_[i];
  if (from_us <= until_us) return t_us >= from_us && t_us < until_us;
  return specs_[i].active_at(t_us);
}

void FaultState::on_step(int64_t t_us, int64_t dt_us) {
  for (size_t i = 0; i < specs_.size(); ++i) {
    if (in_force(i, t_us)) active_us_[i] += dt_us;
  }
}

std::vector<double> FaultState::active_s() const {
  std::vector<double> out;
  // divided, not multiplied: the nearest double to the microsecond count (metrics.cpp)
  for (const int64_t us : active_us_) out.push_back(static_cast<double>(us) / 1e6);
  return out;
}

std::string FaultState::active_names(int64_t t_us) const {
  std::string out;
  for (size_t i = 0; i < specs_.size(); ++i) {
    if (!in_force(i, t_us)) continue;
    if (!out.empty()) out += '+';
    out += specs_[i].name();
  }
  return out;
}

}  // namespace hribench::core
