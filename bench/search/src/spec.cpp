// Search files: reading and checking them, and writing them out in full.
#include "hribench/search/spec.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "hribench/core/plausible_ranges.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/core/strict_yaml.h"
#include "hribench/core/version.h"
#include "hribench/search/space.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/study_header.h"

namespace hribench::search {
namespace {

using core::describe;
using core::StrictReader;
using core::YamlEntries;
using core::YamlEntry;
using core::YamlValue;

constexpr std::string_view kSearchKeys[] = {"name",
                                            "base",
                                            "scenario",
                                            "algorithms",
                                            "seed",
                                            "budget",
                                            "population",
                                            "elite_fraction",
                                            "smoothing",
                                            "min_sd",
                                            "random_baseline",
                                            "objective",
                                            "room",
                                            "max_person_speed_mps",
                                            "vary",
                                            "expanded"};
constexpr std::string_view kKindKeys[] = {"range", "polar"};
constexpr std::string_view kPolarKeys[] = {"center", "distance_m", "bearing_deg"};
constexpr std::string_view kObjectiveKeys[] = {"minimize", "maximize"};
constexpr std::string_view kBooleans[] = {"false", "true"};
constexpr const char* kSearchWhat = "the search";

/// The most runs per algorithm: each is held only as its objective, but 10^6 runs at 5 ms
/// are already an hour and a half on one core.
constexpr uint64_t kMaxBudget = 1'000'000;
/// The fastest a person is ever proposed to walk or run, m/s: a brisk walk is 1.5 to
/// 2 m/s and walking turns into running about 2.5 m/s (the limit of plausibility).
constexpr double kHumanSpeedLimitMps = 2.5;

/// Why the scenario path `path` cannot be searched; nullptr when it can.
const char* why_fixed(const std::string& path) {
  if (path == "seed") return "every run uses the base scenario's seed, so a case is reproducible";
  if (path == "name") return "the worst cases are named after the search";
  if (path == "robot.algorithm") return "list the algorithms under `algorithms:` instead";
  return nullptr;
}

/// A list [lo, hi] of two numbers with lo <= hi, each in `range`.
std::pair<double, double> read_interval(const StrictReader& r, const YamlValue& v,
                                        const core::Range& range) {
  if (!v.node.IsSequence() || v.node.size() != 2) {
    r.fail(v.where(), fmt::format("{} must be a list of 2 numbers [lo, hi], got {}", v.name,
                                  describe(v.node)));
  }
  const YAML::Node lo = v.node[0], hi = v.node[1];
  const double a = r.number({lo, lo, v.name + "[0]"}, range);
  const double b = r.number({hi, hi, v.name + "[1]"}, range);
  if (b < a) r.fail(v.node, fmt::format("{} needs lo <= hi, got [{}, {}]", v.name, a, b));
  return {a, b};
}

Bound read_bound(const StrictReader& r, const YAML::Node& key, const YAML::Node& value,
                 double max_speed_mps) {
  Bound b;
  b.path = key.Scalar();
  b.key_mark = sweep::file_mark(key);
  b.value_mark = sweep::file_mark(value.IsNull() ? key : value);
  std::string why;
  const auto steps = sweep::split_path(b.path, &why);
  if (!steps) r.fail(key, fmt::format("vary '{}': bad scenario path: {}", b.path, why));
  b.steps = *steps;
  if (const char* fixed = why_fixed(b.path)) {
    r.fail(key, fmt::format("vary '{}': cannot be varied: {}", b.path, fixed));
  }
  // a bare list is the commonest slip (`x: [0, 1]` for `x: {range: [0, 1]}`): say the fix
  if (value.IsSequence()) {
    r.fail(value, fmt::format("vary '{}' must be a map, got {}; for an interval to search, "
                              "write {{range: [lo, hi]}}",
                              b.path, describe(value)));
  }
  const std::string what = fmt::format("vary '{}'", b.path);
  const YamlEntries e = r.entries({value, key, what}, what.c_str(), kKindKeys);
  if (e.items.size() != 1) {
    r.fail(e.items.empty() ? e.map : e.items[1].value.key,
           fmt::format("vary '{}' needs exactly one of: range, polar", b.path));
  }
  const YamlEntry& kind = e.items[0];
  if (kind.key == "range") {
    b.kind = BoundKind::kRange;
    std::tie(b.lo, b.hi) = read_interval(r, {kind.value.node, kind.value.key, "range"}, {});
    const std::string& last = b.steps.back().key;
    if ((last == "speed_mps" || last == "desired_speed_mps") && b.hi > max_speed_mps) {
      r.fail(kind.value.where(),
             fmt::format("vary '{}': a person faster than max_person_speed_mps = {} m/s is never "
                         "proposed; the range must end at or below it, got {}",
                         b.path, max_speed_mps, b.hi));
    }
    return b;
  }
  b.kind = BoundKind::kPolar;
  const YamlEntries p = r.entries(kind.value, "a polar bound", kPolarKeys);
  for (std::string_view k : kPolarKeys) {
    if (p.find(k) == nullptr) r.fail_missing(p, k, "a polar bound");
  }
  const sim::Vec2 c = r.point(p.find("center")->value);
  b.center_x = c.x();
  b.center_y = c.y();
  std::tie(b.distance_lo_m, b.distance_hi_m) =
      read_interval(r, p.find("distance_m")->value, core::closed(0.0, 1000.0));
  const YamlValue& bearing = p.find("bearing_deg")->value;
  std::tie(b.bearing_lo_deg, b.bearing_hi_deg) =
      read_interval(r, bearing, core::closed(-720.0, 720.0));
  if (b.bearing_hi_deg - b.bearing_lo_deg > 360.0) {
    r.fail(bearing.where(), fmt::format("bearing_deg spans at most 360 deg, got [{}, {}]",
                                        b.bearing_lo_deg, b.bearing_hi_deg));
  }
  return b;
}

bool read_bool(const StrictReader& r, const YamlValue& v) {
  return r.choose(v, kBooleans, "a boolean") == 1;
}

}  // namespace

bool Bound::periodic(size_t k) const {
  return kind == BoundKind::kPolar && k == 1 && bearing_hi_deg - bearing_lo_deg == 360.0;
}

size_t Search::dims() const {
  size_t n = 0;
  for (const auto& b : vary) n += b.dims();
  return n;
}

size_t default_population(size_t budget) {
  return std::min(budget, std::max<size_t>(8, budget / 10));
}

Search load_search_file(const std::string& path) {
  return parse_search(sweep::load_study_document(path, "search"), path,
                      std::filesystem::path(path).parent_path());
}

Search parse_search(const YAML::Node& root, const std::string& source,
                    const std::filesystem::path& base_dir) {
  const StrictReader r(source);
  Search s;
  s.source = source;
  sweep::StudyTop top = sweep::read_study(r, root, base_dir, "search", kSearchKeys);
  const YamlEntries& e = top.entries;
  s.study = std::move(top.header);
  if (const YamlEntry* v = e.find("budget"); v != nullptr) {
    s.budget = r.count(v->value, 1, kMaxBudget);
  }
  s.population = default_population(s.budget);
  if (const YamlEntry* v = e.find("population"); v != nullptr) {
    s.population = r.count(v->value, 2, kMaxBudget);
    s.population_given = true;
    if (s.population > s.budget) {
      r.fail(v->value.where(), fmt::format("population ({}) must be at most the budget ({})",
                                           s.population, s.budget));
    }
  }
  if (const YamlEntry* v = e.find("elite_fraction"); v != nullptr) {
    s.elite_fraction = r.number(v->value, core::open(0.0, 1.0));
  }
  if (const YamlEntry* v = e.find("smoothing"); v != nullptr) {
    s.smoothing = r.number(v->value, core::positive_up_to(1.0));
  }
  if (const YamlEntry* v = e.find("min_sd"); v != nullptr) {
    s.min_sd = r.number(v->value, core::closed(0.0, 1.0));
  }
  if (const YamlEntry* v = e.find("random_baseline"); v != nullptr) {
    s.random_baseline = read_bool(r, v->value);
  }
  if (const YamlEntry* v = e.find("objective"); v != nullptr) {
    const YamlEntries o = r.entries(v->value, "the objective", kObjectiveKeys);
    if (o.items.size() != 1) {
      r.fail(o.items.empty() ? o.map : o.items[1].value.key,
             "the objective needs exactly one of: minimize, maximize");
    }
    s.objective.maximize = o.items[0].key == "maximize";
    s.objective.metric = r.scalar(o.items[0].value, "a metric name");
    const auto& names = sweep::result_metric_names();
    const auto it = std::find(names.begin(), names.end(), s.objective.metric);
    if (it == names.end() || s.objective.metric == "avg_speed_mps") {
      std::vector<std::string_view> allowed;
      for (const auto& n : names) {
        if (n != "avg_speed_mps") allowed.push_back(n);
      }
      r.fail(o.items[0].value.where(),
             fmt::format("'{}' is not a numeric metric of summary.json {}", s.objective.metric,
                         core::expected_list(s.objective.metric, allowed)));
    }
  }
  {
    const auto& names = sweep::result_metric_names();
    s.objective.metric_index = static_cast<size_t>(
        std::find(names.begin(), names.end(), s.objective.metric) - names.begin());
  }
  if (const YamlEntry* v = e.find("room"); v != nullptr) {
    const YAML::Node& n = v->value.node;
    if (!n.IsSequence() || n.size() != 2) {
      r.fail(v->value.where(),
             fmt::format("room must be [[x0, y0], [x1, y1]], got {}", describe(n)));
    }
    const YAML::Node a = n[0], b = n[1];
    const sim::Vec2 lo = r.point({a, a, "room[0]"});
    const sim::Vec2 hi = r.point({b, b, "room[1]"});
    if (!(lo.x() < hi.x() && lo.y() < hi.y())) {
      r.fail(n, "room needs its first corner below and left of its second");
    }
    s.room = {lo, hi};
  }
  if (const YamlEntry* v = e.find("max_person_speed_mps"); v != nullptr) {
    s.max_person_speed_mps = r.number(v->value, core::positive_up_to(kHumanSpeedLimitMps));
  }

  const YamlEntry* vary = e.find("vary");
  if (vary == nullptr) r.fail_missing(e, "vary", kSearchWhat);
  const YAML::Node& map = vary->value.node;
  if (!map.IsMap() || map.size() == 0) {
    r.fail(vary->value.where(),
           fmt::format("vary must be a non-empty map of scenario paths, got {}", describe(map)));
  }
  sweep::for_each_vary_key(r, map, [&](const YAML::Node& key, const YAML::Node& value) {
    s.vary.push_back(read_bound(r, key, value, s.max_person_speed_mps));
  });
  check_bounds(s);
  return s;
}

std::string search_expanded_yaml(const Search& s) {
  YAML::Emitter e;
  const auto num = [](double v) { return core::format_number(v); };
  const auto pair = [&](double a, double b) {
    e << YAML::Flow << YAML::BeginSeq << num(a) << num(b) << YAML::EndSeq;
  };
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.study.name;
  e << YAML::Key << "seed" << YAML::Value << s.study.seed;
  e << YAML::Key << "algorithms" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (auto a : s.study.algorithms) e << controller::algorithm_name(a);
  e << YAML::EndSeq;
  e << YAML::Key << "budget" << YAML::Value << s.budget;
  e << YAML::Key << "population" << YAML::Value << s.population;
  e << YAML::Key << "elite_fraction" << YAML::Value << num(s.elite_fraction);
  e << YAML::Key << "smoothing" << YAML::Value << num(s.smoothing);
  e << YAML::Key << "min_sd" << YAML::Value << num(s.min_sd);
  e << YAML::Key << "random_baseline" << YAML::Value << (s.random_baseline ? "true" : "false");
  e << YAML::Key << "objective" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
    << (s.objective.maximize ? "maximize" : "minimize") << YAML::Value << s.objective.metric
    << YAML::EndMap;
  e << YAML::Key << "room" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  pair(s.room.min.x(), s.room.min.y());
  pair(s.room.max.x(), s.room.max.y());
  e << YAML::EndSeq;
  e << YAML::Key << "max_person_speed_mps" << YAML::Value << num(s.max_person_speed_mps);
  e << YAML::Key << "vary" << YAML::Value << YAML::BeginMap;
  for (const auto& b : s.vary) {
    e << YAML::Key << b.path << YAML::Value << YAML::Flow << YAML::BeginMap;
    if (b.kind == BoundKind::kRange) {
      e << YAML::Key << "range" << YAML::Value;
      pair(b.lo, b.hi);
    } else {
      e << YAML::Key << "polar" << YAML::Value << YAML::BeginMap;
      e << YAML::Key << "center" << YAML::Value;
      pair(b.center_x, b.center_y);
      e << YAML::Key << "distance_m" << YAML::Value;
      pair(b.distance_lo_m, b.distance_hi_m);
      e << YAML::Key << "bearing_deg" << YAML::Value;
      pair(b.bearing_lo_deg, b.bearing_hi_deg);
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::Key << "scenario" << YAML::Value << s.study.scenario_node;
  e << YAML::Key << "expanded" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "note" << YAML::Value
    << "written by hribench; ignored when this file is read back as a search, except base";
  e << YAML::Key << "version" << YAML::Value << core::kVersion;
  e << YAML::Key << "base" << YAML::Value << s.study.base;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace hribench::search
