#include "hribench/sim/sonar.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hribench::sim {
namespace {

// Entry distance of the ray origin + t e (t >= 0) into the disc, if it hits.
std::optional<double> ray_disc_entry(const Vec2& w, const Vec2& e, double r) {
  const double along = w.dot(e);
  const double perp2 = w.squaredNorm() - along * along;
  if (along <= 0.0 || perp2 > r * r) return std::nullopt;
  return std::max(0.0, along - std::sqrt(r * r - perp2));
}

// A convex polygon of at most 8 vertices, clipped in place.
struct Polygon {
  std::array<Vec2, 8> v;
  int n = 0;
};

// Keeps the part of `p` with n . (x - o) >= 0 (Sutherland-Hodgman, one plane).
Polygon clip(const Polygon& p, const Vec2& o, const Vec2& n) {
  Polygon out;
  for (int i = 0; i < p.n; ++i) {
    const Vec2& a = p.v[i];
    const Vec2& b = p.v[(i + 1) % p.n];
    const double da = n.dot(a - o), db = n.dot(b - o);
    if (da >= 0.0) out.v[out.n++] = a;
    if ((da >= 0.0) != (db >= 0.0)) out.v[out.n++] = a + (da / (da - db)) * (b - a);
  }
  return out;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + f * ab - p).norm();
}

}  // namespace

BeamDirections beam_directions(const Beam& beam) {
  return {unit(beam.heading_rad), unit(beam.heading_rad - beam.half_angle_rad),
          unit(beam.heading_rad + beam.half_angle_rad), std::cos(beam.half_angle_rad)};
}

std::optional<double> range_to_disc(const Beam& beam, const Vec2& c, double r) {
  return range_to_disc(beam, beam_directions(beam), c, r);
}

std::optional<double> range_to_disc(const Beam& beam, const BeamDirections& dirs, const Vec2& c,
                                    double r) {
  const Vec2 w = c - beam.origin;
  const double d = w.norm();
  if (d <= r) return 0.0;
  // the disc's nearest point lies along w: inside the cone when w is
  if (w.dot(dirs.axis) >= d * dirs.cos_half) return d - r;
  // otherwise the nearest point of disc-and-cone is where an edge ray enters the disc
  std::optional<double> best;
  for (const Vec2* edge : {&dirs.low_edge, &dirs.high_edge}) {
    if (auto t = ray_disc_entry(w, *edge, r)) best = best ? std::min(*best, *t) : *t;
  }
  return best;
}

std::optional<double> range_to_box(const Beam& beam, const Box& box) {
  return range_to_box(beam, beam_directions(beam), box);
}

std::optional<double> range_to_box(const Beam& beam, const BeamDirections& dirs, const Box& box) {
  if (distance_to_box(box, beam.origin) == 0.0) return 0.0;
  Polygon p;
  p.n = 4;
  p.v[0] = box.min;
  p.v[1] = {box.max.x(), box.min.y()};
  p.v[2] = box.max;
  p.v[3] = {box.min.x(), box.max.y()};
  // the cone is the intersection of two half-planes through the origin, each holding the axis
  // the edges are the directions' (unit() of the same angles, so the same bits): a ping
  // worked them out once for all its targets instead of two sines and cosines a box
  const Vec2& left_edge = dirs.high_edge;
  const Vec2& right_edge = dirs.low_edge;
  p = clip(p, beam.origin, Vec2(left_edge.y(), -left_edge.x()));
  p = clip(p, beam.origin, Vec2(-right_edge.y(), right_edge.x()));
  if (p.n == 0) return std::nullopt;
  double best = INFINITY;
  for (int i = 0; i < p.n; ++i) {
    best = std::min(best, point_segment_distance(beam.origin, p.v[i], p.v[(i + 1) % p.n]));
  }
  return best;
}

double speed_of_sound_mps(double temperature_c) {
  return 331.3 * std::sqrt(1.0 + temperature_c / 273.15);
}

}  // namespace hribench::sim
