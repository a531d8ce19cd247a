// The search space: unit-cube points, their values and scenarios, plausibility.
#include "hribench/search/space.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/core/strict_yaml.h"
#include "hribench/sweep/expansion.h"
#include "hribench/sweep/scenario_path.h"
#include "hribench/sweep/stats.h"

namespace hribench::search {
namespace {

/// Salt of the stream check_bounds draws from, apart from every proposal stream.
constexpr uint64_t kCheckSalt = 0xc4ec'6b0a'd5e1'11edULL;

/// Rounds to 1e-6: values enter the scenario as short decimals.
double round6(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // no "-0" in a file
}

YAML::Node number_node(double v) {
  return YAML::Node(core::format_number(v));
}

/// A range's value at coordinate u.
double range_value(const Bound& b, double u) {
  return std::clamp(round6(b.lo + u * (b.hi - b.lo)), b.lo, b.hi);
}

/// A polar point at coordinates (u0, u1).
sim::Vec2 polar_value(const Bound& b, double u0, double u1) {
  const double d = b.distance_lo_m + u0 * (b.distance_hi_m - b.distance_lo_m);
  const double a =
      (b.bearing_lo_deg + u1 * (b.bearing_hi_deg - b.bearing_lo_deg)) * std::numbers::pi / 180.0;
  return {round6(b.center_x + d * std::cos(a)), round6(b.center_y + d * std::sin(a))};
}

YAML::Node point_node(const sim::Vec2& p) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.push_back(number_node(p.x()));
  n.push_back(number_node(p.y()));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

/// Whether a disc of radius r at p lies wholly inside the room.
bool inside_room(const sim::Box& room, const sim::Vec2& p, double r) {
  return p.x() - r >= room.min.x() && p.x() + r <= room.max.x() && p.y() - r >= room.min.y() &&
         p.y() + r <= room.max.y();
}

/// Whether the segment a-b meets the box (Liang-Barsky clipping of the segment to the box).
bool segment_meets_box(const sim::Vec2& a, const sim::Vec2& b, const sim::Box& box) {
  double t0 = 0.0, t1 = 1.0;
  const sim::Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = box.min[axis] - a[axis], hi = box.max[axis] - a[axis];
    if (d[axis] == 0.0) {
      if (lo > 0.0 || hi < 0.0) return false;
      continue;
    }
    double ta = lo / d[axis], tb = hi / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

double point_segment_distance(const sim::Vec2& p, const sim::Vec2& a, const sim::Vec2& b) {
  const sim::Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

[[noreturn]] void fail_at(const Search& s, FileMark at, const std::string& message) {
  throw core::YamlError(s.source, at.line, at.column, message);
}

}  // namespace

std::vector<YAML::Node> point_values(const Search& search, const UnitPoint& u) {
  std::vector<YAML::Node> values;
  size_t k = 0;
  for (const auto& b : search.vary) {
    if (b.kind == BoundKind::kRange) {
      values.push_back(number_node(range_value(b, u[k])));
    } else {
      values.push_back(point_node(polar_value(b, u[k], u[k + 1])));
    }
    k += b.dims();
  }
  return values;
}

std::vector<std::string> value_columns(const Search& search) {
  std::vector<std::string> cols;
  for (const auto& b : search.vary) {
    if (b.kind == BoundKind::kRange) {
      cols.push_back(b.path);
    } else {
      cols.push_back(b.path + ".x");
      cols.push_back(b.path + ".y");
    }
  }
  return cols;
}

std::vector<std::string> value_cells(const Search& search, const UnitPoint& u) {
  std::vector<std::string> cells;
  size_t k = 0;
  for (const auto& b : search.vary) {
    if (b.kind == BoundKind::kRange) {
      cells.push_back(core::format_number(range_value(b, u[k])));
    } else {
      const sim::Vec2 p = polar_value(b, u[k], u[k + 1]);
      cells.push_back(core::format_number(p.x()));
      cells.push_back(core::format_number(p.y()));
    }
    k += b.dims();
  }
  return cells;
}

double segment_box_distance(const sim::Vec2& a, const sim::Vec2& b, const sim::Box& box) {
  if (segment_meets_box(a, b, box)) return 0.0;
  // apart, the nearest pair has an end of the segment or a corner of the box in it
  double d = std::min(sim::distance_to_box(box, a), sim::distance_to_box(box, b));
  const std::array<sim::Vec2, 4> corners = {box.min, sim::Vec2(box.max.x(), box.min.y()), box.max,
                                            sim::Vec2(box.min.x(), box.max.y())};
  for (const auto& c : corners) d = std::min(d, point_segment_distance(c, a, b));
  return d;
}

std::optional<std::string> implausible(const core::Scenario& s, const sim::Box& room,
                                       double max_speed_mps) {
  const double robot_r = s.platform.base_radius_m;
  for (size_t i = 0; i < s.humans.size(); ++i) {
    const sim::HumanSpec& h = s.humans[i];
    const double r = h.radius_m;
    const int who = static_cast<int>(i) + 1;
    if (h.model != sim::HumanModelKind::kScripted && h.desired_speed_mps > max_speed_mps) {
      return fmt::format("person {} would walk at {} m/s, faster than {} m/s", who,
                         h.desired_speed_mps, max_speed_mps);
    }
    if (!inside_room(room, h.start, r)) {
      return fmt::format("person {} starts at [{}, {}], not wholly inside the room", who,
                         h.start.x(), h.start.y());
    }
    if ((h.start - s.robot.start).norm() <= robot_r + r) {
      return fmt::format("person {} starts at [{}, {}], overlapping the robot", who, h.start.x(),
                         h.start.y());
    }
    sim::Vec2 at = h.start;
    for (size_t k = 0; k < h.path.size(); ++k) {
      const sim::Leg& leg = h.path[k];
      if (leg.is_wait) continue;
      if (leg.speed_mps > max_speed_mps) {
        return fmt::format("person {} walks leg {} at {} m/s, faster than {} m/s", who, k + 1,
                           leg.speed_mps, max_speed_mps);
      }
      if (!inside_room(room, leg.target, r)) {
        return fmt::format("person {} walks leg {} to [{}, {}], not wholly inside the room", who,
                           k + 1, leg.target.x(), leg.target.y());
      }
      for (size_t o = 0; o < s.obstacles.size(); ++o) {
        if (segment_box_distance(at, leg.target, s.obstacles[o]) < r) {
          return fmt::format("person {} walks leg {} through obstacle {}", who, k + 1, o + 1);
        }
      }
      at = leg.target;
    }
  }
  return std::nullopt;
}

Candidate make_candidate(const Search& search, const UnitPoint& u) {
  Candidate c;
  YAML::Node node = YAML::Clone(search.study.scenario_node);
  const std::vector<YAML::Node> values = point_values(search, u);
  for (size_t j = 0; j < values.size(); ++j) {
    if (std::string why = sweep::apply_path(node, search.vary[j].steps, values[j]); !why.empty()) {
      c.why = fmt::format("vary '{}': {}", search.vary[j].path, why);
      return c;
    }
  }
  core::Scenario s;
  try {
    s = core::parse_scenario(node, search.source);
  } catch (const core::YamlError& e) {
    c.why = e.message();
    return c;
  }
  if (auto why = implausible(s, search.room, search.max_person_speed_mps)) {
    c.why = *why;
    return c;
  }
  s.source = search.study.base.empty() ? search.source : search.study.base;
  c.scenario = std::move(s);
  return c;
}

void check_bounds(const Search& search) {
  // each entry alone, at the ends of its bounds (the others at the base's values)
  for (const auto& b : search.vary) {
    std::vector<YAML::Node> ends;
    if (b.kind == BoundKind::kRange) {
      ends = {number_node(b.lo), number_node(b.hi)};
    } else {
      ends = {point_node(polar_value(b, 0.0, 0.0)), point_node(polar_value(b, 1.0, 1.0))};
    }
    for (const auto& end : ends) {
      YAML::Node node = YAML::Clone(search.study.scenario_node);
      if (std::string why = sweep::apply_path(node, b.steps, end); !why.empty()) {
        fail_at(search, b.key_mark, fmt::format("vary '{}': {}", b.path, why));
      }
      try {
        core::parse_scenario(node, search.source);
      } catch (const core::YamlError& e) {
        const bool unknown = e.message().rfind("unknown key", 0) == 0;
        fail_at(search, unknown ? b.key_mark : b.value_mark,
                fmt::format("vary '{}': {} (at the bound's end {})", b.path, e.message(),
                            sweep::value_cell(end)));
      }
    }
  }
  // some plausible case exists
  sweep::SplitMix64 rng(sweep::derive_seed(search.study.seed ^ kCheckSalt, 0));
  std::string last;
  for (int t = 0; t < kMaxTries; ++t) {
    UnitPoint u(search.dims());
    for (double& x : u) x = rng.uniform01();
    const Candidate c = make_candidate(search, u);
    if (c.scenario) return;
    last = c.why;
  }
  fail_at(search, search.vary.front().key_mark,
          fmt::format("none of {} cases drawn within the bounds is plausible; the last: {}",
                      kMaxTries, last));
}

}  // namespace hribench::search
