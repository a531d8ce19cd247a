// The search space: a point of the unit cube [0, 1]^d, the values it stands for (one per
// `vary` entry), the scenario those values make, and whether that scenario is plausible.
//
// Coordinates map linearly onto each bound: a range's number is lo + u (hi - lo); a polar
// point is centre + d (cos b, sin b) with d = d_lo + u0 (d_hi - d_lo) and
// b = b_lo + u1 (b_hi - b_lo). Values are rounded to 1e-6 (a micrometre, a microsecond)
// before they enter the scenario, so worst.yaml reads well and reproduces the run exactly.
#ifndef HRIBENCH_SEARCH_SPACE_H_
#define HRIBENCH_SEARCH_SPACE_H_

#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/core/scenario.h"
#include "hribench/search/spec.h"
#include "hribench/sim/geometry.h"

namespace hribench::search {

/// A point of the search: one coordinate per dimension, each in [0, 1].
using UnitPoint = std::vector<double>;

/// The values of `u`: one YAML node per vary entry, a number or [x, y].
std::vector<YAML::Node> point_values(const Search& search, const UnitPoint& u);

/// The runs.csv columns of the values: a range's path; PATH.x and PATH.y for a polar point.
std::vector<std::string> value_columns(const Search& search);
/// The runs.csv cells of `u`'s values, one per value_columns() entry.
std::vector<std::string> value_cells(const Search& search, const UnitPoint& u);

/// The scenario of a point, or why there is none.
struct Candidate {
  std::optional<core::Scenario> scenario;  ///< Set when the values make a plausible scenario.
  std::string why;                         ///< Otherwise: what is wrong, for a message.
};

/// The base scenario with `u`'s values at their paths, validated by core::parse_scenario
/// (a value it refuses makes no candidate), then checked by implausible(). The scenario's
/// seed is the base's, its source the search file's base.
Candidate make_candidate(const Search& search, const UnitPoint& u);

/// Why a person of `scenario` does what nobody would, or nullopt: walking (a path leg's
/// speed_mps, or a reactive person's desired_speed_mps) faster than `max_speed_mps`; a start
/// or a path point outside `room` (the whole body inside); a start that overlaps the robot's
/// disc; a straight path leg whose swept body meets an obstacle (a wall or box).
std::optional<std::string> implausible(const core::Scenario& scenario, const sim::Box& room,
                                       double max_speed_mps);

/// Least distance between the segment a-b and the box, m; 0 when they meet.
double segment_box_distance(const sim::Vec2& a, const sim::Vec2& b, const sim::Box& box);

/// Checks a parsed search against its base scenario before anything runs: each bound's ends
/// alone must make a valid scenario (a path the schema lacks, a list index past the end, a
/// value out of range is an error at the vary key or its bounds), and some plausible case
/// must exist (kMaxTries uniform draws, else an error at `vary` with the last reason).
/// parse_search calls it; throws core::YamlError.
void check_bounds(const Search& search);

/// The most draws a proposal may take before it gives up on a plausible case (rejection
/// sampling with a bound on tries).
inline constexpr int kMaxTries = 1000;

}  // namespace hribench::search

#endif  // HRIBENCH_SEARCH_SPACE_H_
