#include "hribench/sim/geometry.h"

#include <algorithm>

namespace hribench::sim {

double distance_to_box(const Box& box, const Vec2& p) {
  const double dx = std::max({box.min.x() - p.x(), 0.0, p.x() - box.max.x()});
  const double dy = std::max({box.min.y() - p.y(), 0.0, p.y() - box.max.y()});
  return std::hypot(dx, dy);
}

}  // namespace hribench::sim
