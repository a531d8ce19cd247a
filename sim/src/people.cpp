// People's stepping: decisions of the reactive models at people_period_s, the scripted
// clock, and the solid-body rule (nobody presses deeper than kContactDepth_m into anyone
// or anything). docs/people.md.
#include "hribench/sim/people.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "hribench/sim/world.h"
#include "people_internal.h"

namespace hribench::sim {

const HumanModel& social_force_model();
const HumanModel& orca_model();

namespace {

/// Reactive people slow down over this time before a point they stop at, s.
constexpr double kArrive_s = 0.5;
/// A goal they walk through counts as reached this close (centre to point), m.
constexpr double kPassGoal_m = 0.3;
/// A goal they stop at counts as reached this close, m.
constexpr double kStopGoal_m = 0.05;

// Fraction of the move p0 -> p1 before g(f) = distance - limit turns negative, for a
// distance that is convex along the move (disc, box): bisection on the one crossing.
template <class Dist>
double first_crossing(const Vec2& p0, const Vec2& p1, double limit, Dist dist) {
  const double g1 = dist(p1) - limit;
  if (g1 >= 0.0) return 1.0;
  const double g0 = dist(p0) - limit;
  if (g0 < 0.0) return g1 >= g0 ? 1.0 : 0.0;  // already deeper: only not deeper still
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (dist(p0 + mid * (p1 - p0)) >= limit ? lo : hi) = mid;
  }
  return lo;
}

// Clearance of a disc at p (radius r) to everything but person `self`, m.
double free_space_m(const WorldModel& model, const WorldState& s, size_t self, const Vec2& p,
                    double r) {
  double best = (p - s.position).norm() - r - model.platform.base_radius_m;
  for (size_t j = 0; j < model.humans.size(); ++j) {
    if (j == self) continue;
    // a body whose centre is farther than best + both radii cannot lower best: no root
    const double rr = r + model.humans[j].radius_m(), reach = best + rr;
    const double d_sq = (p - s.humans[j]).squaredNorm();
    if (reach > 0.0 && d_sq >= reach * reach) continue;
    best = std::min(best, std::sqrt(d_sq) - rr);
  }
  for (const Box& box : model.obstacles) best = std::min(best, distance_to_box(box, p) - r);
  return best;
}

// allowed_fraction_disc with its first test here, in its own arithmetic: a move that ends
// outside the contact limit (nearly every pair) is 1.0 without the call.
inline double disc_fraction(const Vec2& p0, const Vec2& p1, double r, const Vec2& c, double rc) {
  const double limit = r + rc - kContactDepth_m;
  if ((p1 - c).squaredNorm() >= limit * limit) return 1.0;
  return allowed_fraction_disc(p0, p1, r, c, rc);
}

// The fraction of person h's move p0 -> p1 that keeps every body solid.
double allowed_fraction(const WorldModel& model, const WorldState& s, size_t h, const Vec2& p0,
                        const Vec2& p1) {
  const double r = model.humans[h].radius_m();
  double f = disc_fraction(p0, p1, r, s.position, model.platform.base_radius_m);
  for (size_t j = 0; j < model.humans.size() && f > 0.0; ++j) {
    if (j != h) f = std::min(f, disc_fraction(p0, p1, r, s.humans[j], model.humans[j].radius_m()));
  }
  for (const Box& box : model.obstacles) {
    if (f > 0.0) f = std::min(f, allowed_fraction_box(p0, p1, r, box));
  }
  return f;
}

// A reactive person's position on its straight piece at t_us.
Vec2 piece_position(const PersonState& p, int64_t t_us) {
  return p.piece_from_m + p.command_mps * (static_cast<double>(t_us - p.piece_from_us) * 1e-6);
}

// The people as they perceive each other at a decision.
void fill_view(const WorldModel& model, WorldState& s) {
  s.people_view.resize(model.humans.size());
  for (size_t h = 0; h < model.humans.size(); ++h) {
    s.people_view[h] = {s.humans[h], s.people[h].velocity_mps, model.humans[h].radius_m()};
  }
}

// The social force between every two people of whom at least one walks by the social
// force model, each pair evaluated once: the force on j from i is the exact negation of the
// force on i from j (every term of the interaction changes sign with d and v_i - v_j, and
// theta, |D| and the exponentials do not: IEEE arithmetic is symmetric under negation, so
// this holds to the bit, up to the sign of a component that cancels to zero, which no sum
// with anything else can tell). Empty when nobody uses it.
void fill_social_forces(const WorldModel& model, const WorldState& s, std::vector<Vec2>& out) {
  const size_t n = model.humans.size();
  out.clear();
  size_t social = 0;
  for (const HumanTrack& t : model.humans) {
    if (t.spec().model == HumanModelKind::kSocialForce) ++social;
  }
  if (social < 2) return;  // one person alone computes its own forces as cheaply
  out.assign(n * n, Vec2(0.0, 0.0));
  for (size_t i = 0; i < n; ++i) {
    const bool i_social = model.humans[i].spec().model == HumanModelKind::kSocialForce;
    for (size_t j = i + 1; j < n; ++j) {
      if (!i_social && model.humans[j].spec().model != HumanModelKind::kSocialForce) continue;
      const Body& a = s.people_view[i];
      const Body& b = s.people_view[j];
      const Vec2 f =
          social_force_between(a.position_m, a.velocity_mps, b.position_m, b.velocity_mps);
      out[i * n + j] = f;
      out[j * n + i] = -f;
    }
  }
}

// Whether the person's behaviour reads its heading (the field of view it notices the robot
// in): the others need no atan2 per decision.
bool reads_heading(const HumanSpec& spec) {
  return spec.behavior != Behavior::kRegular && spec.behavior != Behavior::kImpassive;
}

void decide(const WorldModel& model, WorldState& s, double period_s) {
  fill_view(model, s);
  // per-thread scratch: a decision allocates nothing once it has grown
  thread_local std::vector<Vec2> social_forces;
  fill_social_forces(model, s, social_forces);
  Surroundings around;
  around.social_forces = social_forces;
  around.robot = {s.position, s.robot_velocity_mps, model.platform.base_radius_m};
  around.robot_heading_rad = s.heading_rad;
  around.people = s.people_view;
  around.obstacles = model.obstacles;
  around.t_us = s.t_us;
  for (size_t h = 0; h < model.humans.size(); ++h) {
    const HumanModel* mind = human_model(model.humans[h].spec().model);
    if (mind == nullptr) continue;
    PersonState& p = s.people[h];
    // a person faces where it walks, and keeps its facing while standing (kept only for the
    // behaviours that look: nothing else reads it)
    if (reads_heading(model.humans[h].spec()) && p.velocity_mps.squaredNorm() > 1e-4) {
      p.heading_rad = std::atan2(p.velocity_mps.y(), p.velocity_mps.x());
    }
    around.self = h;
    s.people[h].command_mps =
        mind->next_velocity(model.humans[h].spec(), s.people[h], around, period_s);
  }
}

}  // namespace

double allowed_fraction_disc(const Vec2& p0, const Vec2& p1, double r, const Vec2& c, double rc) {
  // in squares, without a root on the common path: |p0 + f d - c|^2 = limit^2
  const double limit = r + rc - kContactDepth_m, limit_sq = limit * limit;
  const Vec2 q0 = p0 - c, q1 = p1 - c;
  const double end_sq = q1.squaredNorm();
  if (end_sq >= limit_sq) return 1.0;
  const double start_sq = q0.squaredNorm();
  if (start_sq < limit_sq) return end_sq >= start_sq ? 1.0 : 0.0;  // already deeper
  const Vec2 d = p1 - p0;
  const double a = d.squaredNorm(), b = 2.0 * d.dot(q0), k = start_sq - limit_sq;
  const double disc = std::max(0.0, b * b - 4.0 * a * k);
  return std::clamp((-b - std::sqrt(disc)) / (2.0 * a), 0.0, 1.0);
}

double held_against_disc_s(const Vec2& p0, const Vec2& v_mps, double r, const Vec2& c, double rc) {
  // allowed_fraction_disc's own arithmetic for the start. Deeper (|q0|^2 < limit^2): it
  // gives 0 for any move that ends deeper still. Exactly at the limit, where a contact's cut
  // leaves a pair (its k is 0 to the bit): the root is (-b - sqrt(b * b)) / 2a, and in binary
  // floating point sqrt(b * b) is |b| exactly, so it is 0 for an inward move (b < 0). Just
  // outside by rounding the root is tiny but not 0: not held
  const double limit = r + rc - kContactDepth_m;
  const Vec2 q0 = p0 - c;
  const double start_sq = q0.squaredNorm(), vv = v_mps.squaredNorm();
  if (!(start_sq <= limit * limit) || vv <= 0.0) return 0.0;
  // |q0 + v t|^2 - |q0|^2 = t (|v|^2 t - 2 inward) with inward = -q0.v, negative until
  // t = 2 inward / |v|^2; up to half that it is at most -t inward. At t >= 1 us and
  // |q0| * 1e-4 m/s inward (|q0| <= limit, some 0.4 m for two people) that is some 1e-11 m^2,
  // where the positions' rounding (coordinates of a few metres) moves it by some 1e-15
  const double inward = -q0.dot(v_mps);
  if (inward <= 1e-4 * std::sqrt(start_sq)) return 0.0;
  return inward / vv;
}

double allowed_fraction_box(const Vec2& p0, const Vec2& p1, double r, const Box& box) {
  return first_crossing(p0, p1, r - kContactDepth_m,
                        [&box](const Vec2& p) { return distance_to_box(box, p); });
}

const HumanModel* human_model(HumanModelKind kind) {
  switch (kind) {
    case HumanModelKind::kSocialForce:
      return &social_force_model();
    case HumanModelKind::kOrca:
      return &orca_model();
    default:
      return nullptr;
  }
}

double draw_number(const Spread& spread, double fixed, std::mt19937_64& rng) {
  // 53-bit uniforms in [0, 1), as the sonar draws them
  const auto uniform01 = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  switch (spread.kind) {
    case Spread::Kind::kNormal: {
      // Box-Muller: always two draws, so the stream after it does not depend on the values
      const double u1 = 1.0 - uniform01(), u2 = uniform01();
      const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
      return std::clamp(spread.mean + spread.sd * z, spread.lo, spread.hi);
    }
    case Spread::Kind::kUniform:
      return spread.lo + (spread.hi - spread.lo) * uniform01();
    default:
      return fixed;
  }
}

void init_people(const WorldModel& model, WorldState& s) {
  s.human_hint.assign(model.humans.size(), 0);
  s.people.assign(model.humans.size(), PersonState{});
  s.robot_prev_m = s.position;
  for (size_t h = 0; h < model.humans.size(); ++h) {
    s.humans.push_back(model.humans[h].position_at(0.0, &s.human_hint[h]));
    const HumanSpec& spec = model.humans[h].spec();
    PersonState& p = s.people[h];
    // the drawn numbers, in the documented order (people.h)
    p.desired_speed_mps = draw_number(spec.desired_speed_spread, spec.desired_speed_mps, s.rng);
    const double dist_m = draw_number(spec.behavior_dist_spread, spec.behavior_dist_m, s.rng);
    p.behavior_dist_m = dist_m > 0.0 ? dist_m : default_behavior_dist_m(spec.behavior);
    p.behavior_duration_s =
        draw_number(spec.behavior_duration_spread, spec.behavior_duration_s, s.rng);
    if (spec.model != HumanModelKind::kScripted) s.people[h].path_us = -1;  // no wait begun
    // face the first goal
    for (const Leg& leg : spec.path) {
      if (!leg.is_wait && leg.target != spec.start) {
        const Vec2 d = leg.target - spec.start;
        s.people[h].heading_rad = std::atan2(d.y(), d.x());
        break;
      }
    }
  }
}

void step_people(const WorldModel& model, WorldState& s, int64_t dt_us) {
  const size_t n = model.humans.size();
  if (n == 0) return;
  const double dt_s = static_cast<double>(dt_us) * 1e-6;

  // the robot as the people see it: its motion over this step
  const Vec2 robot_step = s.position - s.robot_prev_m;
  s.robot_prev_m = s.position;
  s.robot_velocity_mps = robot_step / dt_s;

  // reactive people decide at their own period, from the state at the start of the step
  if (s.t_us - dt_us >= s.people_decide_us) {
    // with nobody reactive a decision changes nothing but the scratch view
    bool reactive = false;
    for (const HumanTrack& t : model.humans) {
      reactive = reactive || t.spec().model != HumanModelKind::kScripted;
    }
    if (reactive) decide(model, s, model.people_period_s);
    // an inline rounding, not a libm call: the hot path is built with -fno-math-errno
    // -fno-trapping-math (cmake/optimisation.cmake)
    const int64_t period_us = std::max<int64_t>(1, std::llround(model.people_period_s * 1e6));
    while (s.people_decide_us <= s.t_us - dt_us) s.people_decide_us += period_us;
    // each reactive person starts a new straight piece from where it stands
    for (size_t h = 0; h < n; ++h) {
      s.people[h].piece_from_m = s.humans[h];
      s.people[h].piece_from_us = s.t_us - dt_us;
    }
  }

  // how far any other body may have come this step: the robot's move plus the fastest person
  double fastest_mps = 0.0;
  for (const HumanTrack& t : model.humans) fastest_mps = std::max(fastest_mps, t.max_speed_mps());
  const double later_m = fastest_mps * dt_s, others_m = robot_step.norm() + later_m;

  for (size_t h = 0; h < n; ++h) {
    const HumanTrack& track = model.humans[h];
    PersonState& p = s.people[h];
    const Vec2 p0 = s.humans[h];
    const bool scripted = track.spec().model == HumanModelKind::kScripted;
    const Vec2 p1 = scripted ? track.position_at(static_cast<double>(p.path_us + dt_us) * 1e-6,
                                                 &s.human_hint[h])
                             : piece_position(p, s.t_us);
    // solid bodies: check contacts only once the free space around the person is used up
    const double move_m = (p1 - p0).norm();
    p.free_m -= move_m + others_m;
    double f = 1.0;
    if (p.free_m < 0.0) {
      f = allowed_fraction(model, s, h, p0, p1);
      // measured before the people after this one have moved in this step: less what they
      // may still walk in it, so the free space holds after a long step too. A move cut at
      // a contact has none (below)
      if (f >= 1.0) {
        p.free_m = free_space_m(model, s, h, p1, track.radius_m()) - kContactDepth_m - later_m;
        if (p.free_m < 0.0) p.free_m = 0.0;
      }
    }
    Vec2 next = p1;
    if (scripted) {
      if (f >= 1.0) {
        p.path_us += dt_us;
      } else {
        // the path clock runs only as far as the body could go: a walker waits at a contact
        const int64_t part_us = static_cast<int64_t>(std::floor(f * static_cast<double>(dt_us)));
        const Vec2 at =
            track.position_at(static_cast<double>(p.path_us + part_us) * 1e-6, &s.human_hint[h]);
        if (allowed_fraction(model, s, h, p0, at) >= 1.0) {
          p.path_us += part_us;
          next = at;
        } else {
          next = p0;
        }
        p.free_m = 0.0;
      }
    } else if (f < 1.0) {
      // cut at a contact: the piece goes on from where the body stopped
      next = p0 + f * (p1 - p0);
      p.free_m = 0.0;
      p.piece_from_m = next;
      p.piece_from_us = s.t_us;
    }
    // a reactive person who walked the whole step on its piece moves at the piece's
    // velocity, exactly: the difference of two positions would carry their rounding,
    // which one long step and many short ones round differently
    p.velocity_mps = !scripted && f >= 1.0 ? p.command_mps : (next - p0) / dt_s;
    s.humans[h] = next;
  }
}

bool robot_presses_person(const WorldModel& model, const WorldState& s, const Vec2& next) {
  for (size_t h = 0; h < model.humans.size(); ++h) {
    const double limit =
        model.platform.base_radius_m + model.humans[h].radius_m() - kContactDepth_m;
    const double d_next = (next - s.humans[h]).squaredNorm();
    if (d_next < limit * limit && d_next < (s.position - s.humans[h]).squaredNorm()) return true;
  }
  return false;
}

namespace detail {

Aim path_aim(const HumanSpec& spec, PersonState& st, const Vec2& pos, int64_t t_us) {
  while (st.goal < spec.path.size()) {
    const Leg& leg = spec.path[st.goal];
    const bool last = st.goal + 1 == spec.path.size();
    if (leg.is_wait) {
      // path_us holds when the wait ends; set on arrival
      if (st.path_us < 0) st.path_us = t_us + std::llround(leg.wait_s * 1e6);
      if (t_us < st.path_us) return {pos, 0.0, true, 0.0};
      ++st.goal;
      st.path_us = -1;
      continue;
    }
    const bool stop = last || spec.path[st.goal + 1].is_wait;
    if ((leg.target - pos).norm() <= (stop ? kStopGoal_m : kPassGoal_m)) {
      ++st.goal;
      st.path_us = -1;
      continue;
    }
    const double speed = leg.speed_mps > 0.0 ? leg.speed_mps : st.desired_speed_mps;
    return {leg.target, speed, stop, 0.0};
  }
  return {pos, 0.0, true, 0.0};
}

Vec2 preferred_velocity(const Aim& aim, const Vec2& pos) {
  const Vec2 d = aim.point - pos;
  const double dist = d.norm() - aim.stop_short_m;
  if (d.norm() < 1e-9 || aim.speed_mps <= 0.0) return {0.0, 0.0};
  double speed = aim.speed_mps;
  if (aim.stop) speed = std::min(speed, std::max(0.0, dist) / kArrive_s);
  return d / d.norm() * speed;
}

}  // namespace detail
}  // namespace hribench::sim
