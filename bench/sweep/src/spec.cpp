// Sweep files: reading and checking them (expansion.cpp turns them into runs).
#include "hribench/sweep/spec.h"

#include <algorithm>
#include <optional>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/core/strict_yaml.h"
#include "hribench/sweep/scenario_path.h"
#include "hribench/sweep/study_header.h"

namespace hribench::sweep {
namespace {

using core::describe;
using core::StrictReader;
using core::YamlEntries;
using core::YamlEntry;

constexpr std::string_view kSweepKeys[] = {"name",       "base",     "scenario",
                                           "algorithms", "baseline", "runs_per_point",
                                           "seed",       "vary",     "expanded"};
constexpr std::string_view kKindKeys[] = {"grid", "uniform", "around", "radius_m"};
constexpr uint64_t kMaxRunsPerPoint = 1'000'000;
/// The most runs a sweep may expand to. Each run is held in memory as a scenario before the
/// first one starts, and 10^6 runs already take hours; a larger sweep is split into several.
constexpr uint64_t kMaxRuns = 1'000'000;

/// Why the scenario path `path` cannot be varied; nullptr when it can.
const char* why_fixed(const std::string& path) {
  if (path == "seed") return "run seeds derive from the sweep's `seed`";
  if (path == "name") return "the scenario name labels every run of the sweep";
  if (path == "robot.algorithm") return "list the algorithms under `algorithms:` instead";
  return nullptr;
}

/// Refuses a grid value that is a map setting a path that cannot be varied, such as
/// `robot: {grid: [{algorithm: base-first}]}` (which slipped past the check of the path).
/// The fixed paths are at most one key below a varied path, so one level is enough.
void check_no_fixed_key(const StrictReader& r, const std::string& path, const YAML::Node& value) {
  if (!value.IsMap()) return;
  for (auto it = value.begin(); it != value.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: `it->` returns a temporary proxy
    if (!key.IsScalar()) continue;     // the scenario's own check reports it
    const std::string inner = path + "." + key.Scalar();
    if (const char* why = why_fixed(inner)) {
      r.fail(key, fmt::format("vary '{}': '{}' cannot be varied: {}", path, inner, why));
    }
  }
}

VarySpec read_vary_entry(const StrictReader& r, const YAML::Node& key, const YAML::Node& value) {
  VarySpec v;
  v.path = key.Scalar();
  v.key_mark = file_mark(key);
  v.value_mark = file_mark(value.IsNull() ? key : value);
  std::string why;
  if (!split_path(v.path, &why)) {
    r.fail(key, fmt::format("vary '{}': bad scenario path: {}", v.path, why));
  }
  if (const char* why = why_fixed(v.path)) {
    r.fail(key, fmt::format("vary '{}': cannot be varied: {}", v.path, why));
  }
  // a bare list is the commonest slip (`x: [1, 2]` for `x: {grid: [1, 2]}`): say the fix
  if (value.IsSequence()) {
    r.fail(value, fmt::format("vary '{}' must be a map, got {}; for these values as grid "
                              "points, write {{grid: [...]}}",
                              v.path, describe(value)));
  }
  const std::string what = fmt::format("vary '{}'", v.path);
  const YamlEntries e = r.entries({value, key, what}, what.c_str(), kKindKeys);
  const YamlEntry* kind = nullptr;
  const YamlEntry* radius = nullptr;
  for (const auto& item : e.items) {
    if (item.key == "radius_m") {
      radius = &item;
      continue;
    }
    if (kind != nullptr) {
      r.fail(item.value.key,
             fmt::format("vary '{}': give one of grid, uniform, around, not both {} and {}", v.path,
                         kind->key, item.key));
    }
    kind = &item;
  }
  if (kind == nullptr) {
    r.fail(e.map, fmt::format("vary '{}' needs one of: grid, uniform, around", v.path));
  }
  if (radius != nullptr && kind->key != "around") {
    r.fail(radius->value.where(), fmt::format("vary '{}': radius_m goes with around", v.path));
  }
  const YAML::Node& spec = kind->value.node;
  if (kind->key == "grid") {
    v.kind = VaryKind::kGrid;
    if (!spec.IsSequence() || spec.size() == 0) {
      r.fail(kind->value.where(), fmt::format("vary '{}': grid must be a non-empty list, got {}",
                                              v.path, describe(spec)));
    }
    for (const auto& item : spec) {
      check_no_fixed_key(r, v.path, item);
      v.grid.push_back(YAML::Clone(item));
      v.grid_marks.push_back(file_mark(item));
    }
  } else if (kind->key == "uniform") {
    v.kind = VaryKind::kUniform;
    if (!spec.IsSequence() || spec.size() != 2) {
      r.fail(kind->value.where(),
             fmt::format("uniform must be a list of 2 numbers [lo, hi], got {}", describe(spec)));
    }
    const YAML::Node lo = spec[0], hi = spec[1];
    v.lo = r.number({lo, lo, "uniform[0]"});
    v.hi = r.number({hi, hi, "uniform[1]"});
    if (v.hi < v.lo) r.fail(spec, fmt::format("vary '{}': uniform needs lo <= hi", v.path));
  } else {
    v.kind = VaryKind::kAround;
    const sim::Vec2 centre = r.point({spec, kind->value.key, "around"});
    v.center_x = centre.x();
    v.center_y = centre.y();
    if (radius == nullptr) {
      r.fail(e.map, fmt::format("vary '{}': around needs radius_m", v.path));
    }
    v.radius_m = r.number(radius->value, core::positive_up_to(core::kInf));
  }
  return v;
}

/// a * b, or nullopt when it does not fit in 64 bits.
std::optional<uint64_t> checked_product(std::optional<uint64_t> a, uint64_t b) {
  uint64_t p = 0;
  if (!a || __builtin_mul_overflow(*a, b, &p)) return std::nullopt;
  return p;
}

std::string count_text(std::optional<uint64_t> n) {
  return n ? fmt::format("{}", *n) : "more than 18446744073709551615";
}

/// Refuses a sweep that expands to more than kMaxRuns runs, computing the count without
/// overflow; the error is at `vary` when the grid alone is too large, else at
/// runs_per_point (the other factors).
void check_run_count(const StrictReader& r, const Sweep& sw, const YamlEntries& e) {
  std::optional<uint64_t> points = 1;
  for (const auto& v : sw.vary) {
    if (v.kind == VaryKind::kGrid) points = checked_product(points, v.grid.size());
  }
  const std::optional<uint64_t> runs =
      checked_product(checked_product(points, static_cast<uint64_t>(sw.runs_per_point)),
                      sw.study.algorithms.size());
  if (runs && *runs <= kMaxRuns) return;
  const YamlEntry* vary = e.find("vary");
  const YamlEntry* reps = e.find("runs_per_point");
  const bool grid_too_large = !points || *points > kMaxRuns;
  const YamlEntry* at = (grid_too_large || reps == nullptr) ? vary : reps;
  r.fail(at != nullptr ? at->value.key : e.map,
         fmt::format("the sweep expands to {} runs ({} grid points x {} runs_per_point x {} "
                     "algorithms); at most {} are allowed: split it into several sweeps",
                     count_text(runs), count_text(points), sw.runs_per_point,
                     sw.study.algorithms.size(), kMaxRuns));
}

}  // namespace

size_t Sweep::num_points() const {
  size_t n = 1;
  for (const auto& v : vary) {
    if (v.kind == VaryKind::kGrid) n *= v.grid.size();
  }
  return n;
}

size_t Sweep::num_replicates() const {
  return num_points() * static_cast<size_t>(runs_per_point);
}

size_t Sweep::num_runs() const {
  return num_replicates() * study.algorithms.size();
}

std::vector<size_t> Sweep::grid_indices(size_t point_id) const {
  std::vector<size_t> idx(vary.size(), 0);
  // the last grid entry varies fastest
  for (size_t j = vary.size(); j-- > 0;) {
    if (vary[j].kind != VaryKind::kGrid) continue;
    idx[j] = point_id % vary[j].grid.size();
    point_id /= vary[j].grid.size();
  }
  return idx;
}

std::vector<std::pair<size_t, size_t>> Sweep::comparisons() const {
  std::vector<std::pair<size_t, size_t>> out;
  if (baseline) {
    for (size_t a = 0; a < study.algorithms.size(); ++a) {
      if (a != *baseline) out.emplace_back(a, *baseline);
    }
    return out;
  }
  for (size_t i = 0; i < study.algorithms.size(); ++i) {
    for (size_t j = i + 1; j < study.algorithms.size(); ++j) out.emplace_back(j, i);
  }
  return out;
}

Sweep load_sweep_file(const std::string& path) {
  return parse_sweep(load_study_document(path, "sweep"), path,
                     std::filesystem::path(path).parent_path());
}

Sweep parse_sweep(const YAML::Node& root, const std::string& source,
                  const std::filesystem::path& base_dir) {
  const StrictReader r(source);
  Sweep sw;
  sw.source = source;
  StudyTop top = read_study(r, root, base_dir, "sweep", kSweepKeys);
  const YamlEntries& e = top.entries;
  sw.study = std::move(top.header);

  if (const YamlEntry* b = e.find("baseline"); b != nullptr) {
    const controller::AlgorithmId id = r.algorithm(b->value);
    const auto at = std::find(sw.study.algorithms.begin(), sw.study.algorithms.end(), id);
    if (at == sw.study.algorithms.end()) {
      std::string listed;
      for (controller::AlgorithmId a : sw.study.algorithms) {
        listed += fmt::format("{}{}", listed.empty() ? "" : ", ", controller::algorithm_name(a));
      }
      r.fail(b->value.where(),
             fmt::format("baseline '{}' is not one of the sweep's algorithms ({})",
                         controller::algorithm_name(id), listed));
    }
    sw.baseline = static_cast<size_t>(at - sw.study.algorithms.begin());
  }

  if (const YamlEntry* n = e.find("runs_per_point"); n != nullptr) {
    sw.runs_per_point = static_cast<int>(r.count(n->value, 1, kMaxRunsPerPoint));
  }

  if (const YamlEntry* vary = e.find("vary"); vary != nullptr && !vary->value.node.IsNull()) {
    const YAML::Node& map = vary->value.node;
    if (!map.IsMap()) {
      r.fail(vary->value.where(),
             fmt::format("vary must be a map of scenario paths, got {}", describe(map)));
    }
    for_each_vary_key(r, map, [&](const YAML::Node& key, const YAML::Node& value) {
      sw.vary.push_back(read_vary_entry(r, key, value));
    });
  }
  // a sweep over robot.params.NAME expands a base that spells every parameter that way, so
  // the base's old robot: spelling (safe_distance_m, ...) cannot clash with the varied one
  for (const auto& v : sw.vary) {
    if (v.path.rfind("robot.params.", 0) == 0) {
      sw.study.scenario_node =
          core::scenario_to_yaml(sw.study.scenario, core::ParamSpelling::kCanonical);
      break;
    }
  }
  check_run_count(r, sw, e);
  return sw;
}

}  // namespace hribench::sweep
