#include <algorithm>
#include <limits>

#include "hribench/sim/world_model.h"

namespace hribench::sim {

HumanTrack::HumanTrack(const HumanSpec& spec)
    : rest_(spec.start), radius_m_(spec.radius_m), spec_(spec) {
  max_speed_mps_ = spec.model == HumanModelKind::kScripted ? 0.0 : spec.desired_speed_mps;
  // a drawn speed is at most the spread's upper end
  if (spec.model != HumanModelKind::kScripted && spec.desired_speed_spread.drawn()) {
    max_speed_mps_ = std::max(max_speed_mps_, spec.desired_speed_spread.hi);
  }
  for (const Leg& leg : spec.path) max_speed_mps_ = std::max(max_speed_mps_, leg.speed_mps);
  double t_s = 0.0;
  Vec2 at = spec.start;
  for (const Leg& leg : spec.path) {
    if (leg.is_wait) {
      if (leg.wait_s > 0.0) segments_.push_back({t_s, t_s + leg.wait_s, at, at});
      t_s += leg.wait_s;
      continue;
    }
    const double length_m = (leg.target - at).norm();
    if (length_m == 0.0) continue;
    const double dt_s = length_m / leg.speed_mps;
    segments_.push_back({t_s, t_s + dt_s, at, leg.target});
    t_s += dt_s;
    at = leg.target;
  }
  rest_ = at;
}

Vec2 HumanTrack::position_at(double t_s, size_t* hint) const {
  size_t i = *hint < segments_.size() ? *hint : 0;
  // walk forward from the hint (queries are nearly always monotonic); restart when earlier
  if (i < segments_.size() && t_s < segments_[i].t0_s) i = 0;
  while (i < segments_.size() && t_s >= segments_[i].t1_s) ++i;
  *hint = i;
  if (i == segments_.size()) return rest_;
  const Segment& s = segments_[i];
  if (t_s <= s.t0_s) return s.p0;
  const double f = (t_s - s.t0_s) / (s.t1_s - s.t0_s);
  return s.p0 + f * (s.p1 - s.p0);
}

HumanTrack::Piece HumanTrack::piece_at(double t_s, size_t* hint) const {
  size_t i = *hint < segments_.size() ? *hint : 0;
  // the same search as position_at, so both agree on the segment
  if (i < segments_.size() && t_s < segments_[i].t0_s) i = 0;
  while (i < segments_.size() && t_s >= segments_[i].t1_s) ++i;
  *hint = i;
  if (i == segments_.size()) return {std::numeric_limits<double>::infinity(), {0.0, 0.0}};
  const Segment& s = segments_[i];
  return {s.t1_s, (s.p1 - s.p0) / (s.t1_s - s.t0_s)};
}

double behavior_dist_m(const HumanSpec& spec) {
  if (spec.behavior_dist_m > 0.0) return spec.behavior_dist_m;
  return default_behavior_dist_m(spec.behavior);
}

double default_behavior_dist_m(Behavior behavior) {
  switch (behavior) {
    case Behavior::kSurprised:
      return 4.0;
    case Behavior::kCurious:
      return 1.5;
    case Behavior::kScared:
      return 3.0;
    case Behavior::kThreatening:
      return 1.4;
    default:
      return 0.0;
  }
}

}  // namespace hribench::sim
