// Plane geometry for the world: points, axis-aligned boxes, discs.
#ifndef HRIBENCH_SIM_GEOMETRY_H_
#define HRIBENCH_SIM_GEOMETRY_H_

#include <cmath>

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

/// Distance from point p to the box, 0 inside.
double distance_to_box(const Box& box, const Vec2& p);

/// Whether a disc of radius r at c overlaps the box (touching counts).
inline bool disc_overlaps_box(const Box& box, const Vec2& c, double r) {
  return distance_to_box(box, c) <= r;
}

/// Unit vector at angle a, rad.
inline Vec2 unit(double a_rad) {
  return {std::cos(a_rad), std::sin(a_rad)};
}

/// Rotates v by a, rad.
inline Vec2 rotate(const Vec2& v, double a_rad) {
  const double c = std::cos(a_rad), s = std::sin(a_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_GEOMETRY_H_
