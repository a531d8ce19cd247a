// Optimal reciprocal collision avoidance (van den Berg, Guy, Lin and Manocha, "Reciprocal
// n-body collision avoidance", 2011), written here from the paper: one half-plane of
// permitted velocities per neighbour, the velocity nearest the preferred one inside all of
// them (a 2-D linear program), and when they leave nothing, the velocity that violates them
// least (the 3-D program). Parameters: CrowdNav's ORCA defaults. docs/people.md.
#include <algorithm>
#include <cmath>
#include <vector>

#include "people_internal.h"

namespace hribench::sim {
namespace {

constexpr double kNeighborDist_m = 10.0;    // CrowdNav neighbor_dist
constexpr size_t kMaxNeighbors = 10;        // CrowdNav max_neighbors
constexpr double kTimeHorizon_s = 5.0;      // CrowdNav time_horizon
constexpr double kTimeHorizonObst_s = 5.0;  // CrowdNav time_horizon_obst
constexpr double kEps = 1e-9;
constexpr double kKeepRight_rad = 0.05;  // symmetry breaking, see next_velocity

double det(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// A half-plane of velocities: those to the left of `dir` through `point`.
struct Line {
  Vec2 point{0.0, 0.0};
  Vec2 dir{1.0, 0.0};
};

bool violates(const Line& l, const Vec2& v) {
  return det(l.dir, l.point - v) > 0.0;
}

// The half-plane a neighbour at rel_pos with relative velocity rel_vel (mine minus its)
// leaves me; `share` is my part of the avoidance (1/2 with a reciprocating agent, 1 with a
// static body), `horizon_s` how far ahead it looks, `dt_s` the decision period.
Line avoidance_line(const Vec2& v_me, const Vec2& rel_pos, const Vec2& rel_vel, double r,
                    double horizon_s, double dt_s, double share) {
  const double dist_sq = rel_pos.squaredNorm(), r_sq = r * r;
  Line line;
  Vec2 u;
  if (dist_sq > r_sq) {
    // the velocity obstacle: a cone from the origin, cut off by a disc at rel_pos/horizon
    const Vec2 w = rel_vel - rel_pos / horizon_s;
    const double w_sq = w.squaredNorm(), dot1 = w.dot(rel_pos);
    if (dot1 < 0.0 && dot1 * dot1 > r_sq * w_sq) {
      // nearest boundary point on the cut-off disc
      const double w_len = std::sqrt(w_sq);
      const Vec2 n = w / w_len;
      line.dir = {n.y(), -n.x()};
      u = (r / horizon_s - w_len) * n;
    } else {
      // on one of the cone's legs
      const double leg = std::sqrt(dist_sq - r_sq);
      if (det(rel_pos, w) > 0.0) {
        line.dir = Vec2(rel_pos.x() * leg - rel_pos.y() * r, rel_pos.x() * r + rel_pos.y() * leg) /
                   dist_sq;
      } else {
        line.dir =
            -Vec2(rel_pos.x() * leg + rel_pos.y() * r, -rel_pos.x() * r + rel_pos.y() * leg) /
            dist_sq;
      }
      u = rel_vel.dot(line.dir) * line.dir - rel_vel;
    }
  } else {
    // already touching: get apart within one decision period
    const Vec2 w = rel_vel - rel_pos / dt_s;
    const double w_len = w.norm();
    const Vec2 n = w_len > kEps ? Vec2(w / w_len) : Vec2(-rel_pos.normalized());
    line.dir = {n.y(), -n.x()};
    u = (r / dt_s - w_len) * n;
  }
  line.point = v_me + share * u;
  return line;
}

// On line `k`, the point nearest `opt` (or farthest along `opt` when `direction`) that keeps
// lines 0..k-1 and speed <= radius; false when there is none.
bool solve_on_line(const std::vector<Line>& lines, size_t k, double radius, const Vec2& opt,
                   bool direction, Vec2& result) {
  const Line& l = lines[k];
  const double dot = l.point.dot(l.dir);
  const double disc = dot * dot + radius * radius - l.point.squaredNorm();
  if (disc < 0.0) return false;  // the speed disc misses the line
  const double root = std::sqrt(disc);
  double t_left = -dot - root, t_right = -dot + root;
  for (size_t i = 0; i < k; ++i) {
    const double den = det(l.dir, lines[i].dir);
    const double num = det(lines[i].dir, l.point - lines[i].point);
    if (std::abs(den) <= kEps) {
      if (num < 0.0) return false;  // parallel and on the wrong side
      continue;
    }
    const double t = num / den;
    if (den >= 0.0) {
      t_right = std::min(t_right, t);
    } else {
      t_left = std::max(t_left, t);
    }
    if (t_left > t_right) return false;
  }
  if (direction) {
    result = l.point + (opt.dot(l.dir) > 0.0 ? t_right : t_left) * l.dir;
  } else {
    result = l.point + std::clamp(l.dir.dot(opt - l.point), t_left, t_right) * l.dir;
  }
  return true;
}

// The 2-D program: the velocity nearest `opt` within every line and the speed disc. Returns
// the index of the first line it could not keep (lines.size() when it kept all).
size_t solve_2d(const std::vector<Line>& lines, double radius, const Vec2& opt, bool direction,
                Vec2& result) {
  if (direction) {
    result = opt * radius;
  } else if (opt.squaredNorm() > radius * radius) {
    result = opt.normalized() * radius;
  } else {
    result = opt;
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    if (!violates(lines[i], result)) continue;
    const Vec2 before = result;
    if (!solve_on_line(lines, i, radius, opt, direction, result)) {
      result = before;
      return i;
    }
  }
  return lines.size();
}

// The 3-D program: when the half-planes leave nothing, the velocity that minimises the
// largest violation of the agent lines (from `first` on), keeping the first `hard` lines.
void solve_3d(const std::vector<Line>& lines, size_t hard, size_t first, double radius,
              Vec2& result) {
  // one buffer per thread, so that a decision allocates nothing once it has grown
  thread_local std::vector<Line> projected;
  double depth = 0.0;
  for (size_t i = first; i < lines.size(); ++i) {
    if (det(lines[i].dir, lines[i].point - result) <= depth) continue;
    projected.assign(lines.begin(), lines.begin() + static_cast<long>(hard));
    for (size_t j = hard; j < i; ++j) {
      Line p;
      const double d = det(lines[i].dir, lines[j].dir);
      if (std::abs(d) <= kEps) {
        if (lines[i].dir.dot(lines[j].dir) > 0.0) continue;  // same sense: j adds nothing
        p.point = 0.5 * (lines[i].point + lines[j].point);
      } else {
        p.point = lines[i].point +
                  (det(lines[j].dir, lines[i].point - lines[j].point) / d) * lines[i].dir;
      }
      p.dir = (lines[j].dir - lines[i].dir).normalized();
      projected.push_back(p);
    }
    const Vec2 before = result;
    if (solve_2d(projected, radius, Vec2(-lines[i].dir.y(), lines[i].dir.x()), true, result) <
        projected.size()) {
      result = before;  // in theory never; keep the last answer
    }
    depth = det(lines[i].dir, lines[i].point - result);
  }
}

class Orca final : public HumanModel {
 public:
  Vec2 next_velocity(const HumanSpec& spec, PersonState& st, const Surroundings& around,
                     double dt_s) const override {
    const Body& me = around.people[around.self];
    const Vec2 pos = me.position_m, v = st.velocity_mps;
    const detail::Aim aim = detail::path_aim(spec, st, pos, around.t_us);
    const double v_max = std::max(aim.speed_mps, st.desired_speed_mps);
    const Vec2 preferred = detail::preferred_velocity(aim, pos);

    // per-thread buffers: a decision allocates nothing once they have grown
    thread_local std::vector<Line> lines;
    lines.clear();
    // hard lines first: walls and boxes (a half-plane from each nearest point) and the
    // robot when it is a static obstacle
    for (const Box& box : around.obstacles) {
      const Vec2 q(std::clamp(pos.x(), box.min.x(), box.max.x()),
                   std::clamp(pos.y(), box.min.y(), box.max.y()));
      const Vec2 d = pos - q;
      const double gap = d.norm();
      if (gap < kEps || gap - spec.radius_m > v_max * kTimeHorizonObst_s) continue;
      const Vec2 n = d / gap;
      const double room = gap - spec.radius_m;
      Line l;
      l.point = -n * (room > 0.0 ? room / kTimeHorizonObst_s : room / dt_s);
      l.dir = {n.y(), -n.x()};
      lines.push_back(l);
    }
    if (spec.robot_as == RobotAs::kObstacle) {
      lines.push_back(avoidance_line(v, around.robot.position_m - pos, v,
                                     spec.radius_m + around.robot.radius_m, kTimeHorizonObst_s,
                                     dt_s, 1.0));
    }
    const size_t hard = lines.size();

    // agents: the nearest people within reach, and the robot as an agent
    struct Near {
      double dist_sq;
      size_t j;
    };
    thread_local std::vector<Near> near;
    near.clear();
    for (size_t j = 0; j < around.people.size(); ++j) {
      if (j == around.self) continue;
      const double d_sq = (around.people[j].position_m - pos).squaredNorm();
      if (d_sq < kNeighborDist_m * kNeighborDist_m) near.push_back({d_sq, j});
    }
    if (near.size() > kMaxNeighbors) {
      std::nth_element(near.begin(), near.begin() + kMaxNeighbors - 1, near.end(),
                       [](const Near& a, const Near& b) {
                         return a.dist_sq < b.dist_sq || (a.dist_sq == b.dist_sq && a.j < b.j);
                       });
      near.resize(kMaxNeighbors);
    }
    for (const Near& n : near) {
      const Body& b = around.people[n.j];
      lines.push_back(avoidance_line(v, b.position_m - pos, v - b.velocity_mps,
                                     spec.radius_m + b.radius_m, kTimeHorizon_s, dt_s, 0.5));
    }
    if (spec.robot_as == RobotAs::kAgent &&
        (around.robot.position_m - pos).squaredNorm() < kNeighborDist_m * kNeighborDist_m) {
      lines.push_back(
          avoidance_line(v, around.robot.position_m - pos, v - around.robot.velocity_mps,
                         spec.radius_m + around.robot.radius_m, kTimeHorizon_s, dt_s, 0.5));
    }

    // Exactly symmetric encounters (a head-on swap) stall ORCA: each agent's best velocity
    // is straight on at reduced speed. RVO2's examples add a random perturbation to the
    // preferred velocity; to keep decisions free of random draws, a person with agents
    // around turns its preferred velocity kKeepRight_rad to its right instead.
    Vec2 wish = preferred;
    if (lines.size() > hard) wish = rotate(preferred, -kKeepRight_rad);
    Vec2 result;
    const size_t failed = solve_2d(lines, v_max, wish, false, result);
    if (failed < lines.size()) solve_3d(lines, hard, failed, v_max, result);
    return result;
  }
};

}  // namespace

const HumanModel& orca_model() {
  static const Orca model;
  return model;
}

}  // namespace hribench::sim
