// Plane geometry for the world: points, axis-aligned boxes, discs.
#ifndef HRIBENCH_SIM_GEOMETRY_H_
#define HRIBENCH_SIM_GEOMETRY_H_

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace hribench::sim {

/// A point or vector in the world plane, m.
using Vec2 = Eigen::Vector2d;

/// Axis-aligned box (walls are thin boxes), m.
struct Box {
  Vec2 min{0.0, 0.0};  ///< Lower-left corner.
  Vec2 max{0.0, 0.0};  ///< Upper-right corner.

  /// Field-by-field equality.
  bool operator==(const Box&) const = default;
};

/// The gaps from point p to the box along x and y, m: 0 along an axis whose extent holds p
/// (both 0 inside).
inline Vec2 box_gaps_m(const Box& box, const Vec2& p) {
  return {std::max({box.min.x() - p.x(), 0.0, p.x() - box.max.x()}),
          std::max({box.min.y() - p.y(), 0.0, p.y() - box.max.y()})};
}

/// Distance from point p to the box, 0 inside, m.
inline double distance_to_box(const Box& box, const Vec2& p) {
  const Vec2 gap = box_gaps_m(box, p);
  const double dx = gap.x(), dy = gap.y();
  // beside a side one of them is 0, and hypot(x, +-0) is |x| exactly (C17 Annex F.10.4.3):
  // the same bits without the call (a wall's point is nearly always beside it)
  if (dy == 0.0) return std::abs(dx);
  if (dx == 0.0) return std::abs(dy);
  return std::hypot(dx, dy);
}

/// The square of distance_to_box, m^2: for callers that only compare it with a squared
/// bound. dx^2 + dy^2 rounds differently from the square of distance_to_box (hypot), so
/// a comparison moved from one to the other is exact only where the caller shows it is.
inline double squared_distance_to_box(const Box& box, const Vec2& p) {
  const Vec2 gap = box_gaps_m(box, p);
  return gap.x() * gap.x() + gap.y() * gap.y();
}

/// Whether a disc of radius r at c overlaps the box (touching counts).
inline bool disc_overlaps_box(const Box& box, const Vec2& c, double r) {
  return distance_to_box(box, c) <= r;
}

/// Unit vector at angle a, rad.
inline Vec2 unit(double a_rad) {
  return {std::cos(a_rad), std::sin(a_rad)};
}

/// The angle a, rad, wrapped into [-pi, pi] as std::remainder(a, 2 pi) wraps it, to the
/// bit. An angle already in range is returned as it is, without the libm call: remainder's
/// quotient a / 2 pi rounds to 0 there (at |a| = pi, a tie, to the even 0), so it would
/// return a exactly.
inline double wrap_angle_rad(double a_rad) {
  return std::abs(a_rad) <= std::numbers::pi ? a_rad
                                             : std::remainder(a_rad, 2.0 * std::numbers::pi);
}

/// Rotates v by a, rad.
inline Vec2 rotate(const Vec2& v, double a_rad) {
  const double c = std::cos(a_rad), s = std::sin(a_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_GEOMETRY_H_
