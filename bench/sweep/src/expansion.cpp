// Expanding a sweep into its replicates, and writing it out in full.
#include "hribench/sweep/expansion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/core/version.h"
#include "hribench/sweep/scenario_path.h"
#include "hribench/sweep/stats.h"

namespace hribench::sweep {
namespace {

/// Salt of the streams that draw uniform/around values, so they never coincide with the
/// run seeds (which derive from the bare sweep seed).
constexpr uint64_t kDrawSalt = 0x5eed'd4a3'0f5a'11edULL;

/// The error at a position of the sweep file.
[[noreturn]] void fail(const std::string& source, FileMark at, const std::string& message) {
  throw core::YamlError(source, at.line, at.column, message);
}

YAML::Node number_node(double v) {
  return YAML::Node(fmt::format("{}", v));
}

/// A drawn value of a random entry, from `rng`.
YAML::Node draw(const VarySpec& v, SplitMix64& rng) {
  if (v.kind == VaryKind::kUniform) return number_node(v.lo + (v.hi - v.lo) * rng.uniform01());
  // uniform in the disc: sqrt of a uniform radius fraction, uniform angle
  const double r = v.radius_m * std::sqrt(rng.uniform01());
  const double a = 2.0 * std::numbers::pi * rng.uniform01();
  YAML::Node n(YAML::NodeType::Sequence);
  n.push_back(number_node(v.center_x + r * std::cos(a)));
  n.push_back(number_node(v.center_y + r * std::sin(a)));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

/// Why applying `value` alone at entry `v` makes the base scenario invalid (nullopt: it
/// does not), and whether the fault is the path (an unknown key) rather than the value.
struct Fault {
  std::string message;
  bool in_path = false;
};

std::optional<Fault> check_alone(const Sweep& sweep, const std::vector<PathStep>& steps,
                                 const YAML::Node& value) {
  YAML::Node node = YAML::Clone(sweep.study.scenario_node);
  const std::string why = apply_path(node, steps, value);
  if (!why.empty()) return Fault{why, true};
  try {
    core::parse_scenario(node, sweep.source);
  } catch (const core::YamlError& e) {
    const bool unknown = e.message().rfind("unknown key", 0) == 0;
    return Fault{e.message(), unknown};
  }
  return std::nullopt;
}

[[noreturn]] void fail_vary(const Sweep& sweep, const VarySpec& v, FileMark value_at,
                            const Fault& f, const std::string& context) {
  fail(sweep.source, f.in_path ? v.key_mark : value_at,
       fmt::format("vary '{}': {}{}", v.path, f.message, context));
}

}  // namespace

uint64_t replicate_seed(uint64_t sweep_seed, size_t replicate) {
  return derive_seed(sweep_seed, replicate);
}

std::string value_cell(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << value;
  return e.c_str();
}

std::vector<Replicate> expand_sweep(const Sweep& sweep) {
  std::vector<std::vector<PathStep>> steps;
  for (const auto& v : sweep.vary) {
    std::string why;
    steps.push_back(*split_path(v.path, &why));
  }

  // each value alone first, in file order, so the first bad value is the one reported
  for (size_t j = 0; j < sweep.vary.size(); ++j) {
    const VarySpec& v = sweep.vary[j];
    if (v.kind == VaryKind::kGrid) {
      for (size_t g = 0; g < v.grid.size(); ++g) {
        if (auto f = check_alone(sweep, steps[j], v.grid[g])) {
          fail_vary(sweep, v, v.grid_marks[g], *f, "");
        }
      }
    } else if (v.kind == VaryKind::kUniform) {
      for (double end : {v.lo, v.hi}) {
        if (auto f = check_alone(sweep, steps[j], number_node(end))) {
          fail_vary(sweep, v, v.value_mark, *f, fmt::format(" (at the range end {})", end));
        }
      }
    } else {
      YAML::Node c(YAML::NodeType::Sequence);
      c.push_back(number_node(v.center_x));
      c.push_back(number_node(v.center_y));
      if (auto f = check_alone(sweep, steps[j], c)) {
        fail_vary(sweep, v, v.value_mark, *f, " (at the centre)");
      }
    }
  }

  const bool random = std::any_of(sweep.vary.begin(), sweep.vary.end(),
                                  [](const VarySpec& v) { return v.kind != VaryKind::kGrid; });
  std::vector<Replicate> out;
  out.reserve(sweep.num_replicates());
  const size_t reps = static_cast<size_t>(sweep.runs_per_point);
  for (size_t p = 0; p < sweep.num_points(); ++p) {
    const std::vector<size_t> idx = sweep.grid_indices(p);
    for (size_t r = 0; r < reps; ++r) {
      Replicate rep;
      rep.point_id = p;
      rep.repetition = r;
      rep.seed = replicate_seed(sweep.study.seed, out.size());
      if (!random && r > 0) {
        // grid-only: every repetition of a point is the same scenario with its own seed
        const Replicate& first = out[out.size() - r];
        rep.values = first.values;
        rep.scenario = first.scenario;
        rep.scenario.seed = rep.seed;
        out.push_back(std::move(rep));
        continue;
      }
      SplitMix64 rng(derive_seed(derive_seed(sweep.study.seed ^ kDrawSalt, p), r));
      std::vector<YAML::Node> values;
      for (const auto& v : sweep.vary) {
        values.push_back(v.kind == VaryKind::kGrid ? v.grid[idx[values.size()]] : draw(v, rng));
        rep.values.push_back(value_cell(values.back()));
      }
      YAML::Node node = YAML::Clone(sweep.study.scenario_node);
      for (size_t j = 0; j < values.size(); ++j) {
        if (std::string why = apply_path(node, steps[j], YAML::Clone(values[j])); !why.empty()) {
          fail(sweep.source, sweep.vary[j].key_mark,
               fmt::format("vary '{}': {}", sweep.vary[j].path, why));
        }
      }
      try {
        rep.scenario = core::parse_scenario(node, sweep.source);
      } catch (const core::YamlError& e) {
        const std::string context =
            fmt::format(" (point {}, repetition {}: the values {} together)", p, r, [&] {
              std::string s;
              for (size_t j = 0; j < values.size(); ++j) {
                s += fmt::format("{}{} = {}", j ? ", " : "", sweep.vary[j].path, rep.values[j]);
              }
              return s;
            }());
        // blame the first entry that is bad alone; else the combination, at the first entry
        for (size_t j = 0; j < values.size(); ++j) {
          if (auto f = check_alone(sweep, steps[j], values[j])) {
            const FileMark at = sweep.vary[j].kind == VaryKind::kGrid
                                    ? sweep.vary[j].grid_marks[idx[j]]
                                    : sweep.vary[j].value_mark;
            fail_vary(
                sweep, sweep.vary[j], at, *f,
                fmt::format(" (drawn value {}, point {}, repetition {})", rep.values[j], p, r));
          }
        }
        fail(sweep.source, sweep.vary.empty() ? FileMark{} : sweep.vary[0].key_mark,
             e.message() + context);
      }
      rep.scenario.seed = rep.seed;
      rep.scenario.source = sweep.study.base.empty() ? sweep.source : sweep.study.base;
      out.push_back(std::move(rep));
    }
  }
  return out;
}

std::optional<Shard> parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  Shard s;
  const char* b = text.data();
  const auto [e1, ec1] = std::from_chars(b, b + slash, s.index);
  const auto [e2, ec2] = std::from_chars(b + slash + 1, b + text.size(), s.count);
  if (ec1 != std::errc() || e1 != b + slash || ec2 != std::errc() || e2 != b + text.size() ||
      slash == 0 || slash + 1 == text.size() || s.index < 1 || s.count < 1 || s.index > s.count ||
      s.count > kMaxShards) {
    return std::nullopt;
  }
  return s;
}

std::string sweep_expanded_yaml(const Sweep& sweep, const Shard& shard) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << sweep.study.name;
  e << YAML::Key << "seed" << YAML::Value << sweep.study.seed;
  e << YAML::Key << "runs_per_point" << YAML::Value << sweep.runs_per_point;
  e << YAML::Key << "algorithms" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (auto a : sweep.study.algorithms) e << controller::algorithm_name(a);
  e << YAML::EndSeq;
  if (sweep.baseline) {
    e << YAML::Key << "baseline" << YAML::Value
      << controller::algorithm_name(sweep.study.algorithms[*sweep.baseline]);
  }
  e << YAML::Key << "vary" << YAML::Value;
  if (sweep.vary.empty()) {
    e << YAML::Flow << YAML::BeginMap << YAML::EndMap;
  } else {
    e << YAML::BeginMap;
    for (const auto& v : sweep.vary) {
      e << YAML::Key << v.path << YAML::Value << YAML::Flow << YAML::BeginMap;
      if (v.kind == VaryKind::kGrid) {
        e << YAML::Key << "grid" << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const auto& g : v.grid) e << g;
        e << YAML::EndSeq;
      } else if (v.kind == VaryKind::kUniform) {
        e << YAML::Key << "uniform" << YAML::Value << YAML::Flow << YAML::BeginSeq
          << fmt::format("{}", v.lo) << fmt::format("{}", v.hi) << YAML::EndSeq;
      } else {
        e << YAML::Key << "around" << YAML::Value << YAML::Flow << YAML::BeginSeq
          << fmt::format("{}", v.center_x) << fmt::format("{}", v.center_y) << YAML::EndSeq;
        e << YAML::Key << "radius_m" << YAML::Value << fmt::format("{}", v.radius_m);
      }
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::Key << "scenario" << YAML::Value << sweep.study.scenario_node;
  e << YAML::Key << "expanded" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "note" << YAML::Value
    << "written by hribench; ignored when this file is read back as a sweep, except base";
  e << YAML::Key << "version" << YAML::Value << core::kVersion;
  e << YAML::Key << "base" << YAML::Value << sweep.study.base;
  if (!shard.whole()) {
    e << YAML::Key << "shard" << YAML::Value << fmt::format("{}/{}", shard.index, shard.count);
  }
  e << YAML::Key << "points" << YAML::Value << sweep.num_points();
  e << YAML::Key << "runs" << YAML::Value << sweep.num_runs();
  e << YAML::Key << "run_seed" << YAML::Value
    << "derive_seed(seed, point_id * runs_per_point + repetition), the same for every algorithm";
  e << YAML::Key << "grid" << YAML::Value << YAML::BeginSeq;
  for (size_t p = 0; p < sweep.num_points(); ++p) {
    const std::vector<size_t> idx = sweep.grid_indices(p);
    e << YAML::BeginMap << YAML::Key << "point_id" << YAML::Value << p;
    for (size_t j = 0; j < sweep.vary.size(); ++j) {
      if (sweep.vary[j].kind != VaryKind::kGrid) continue;
      e << YAML::Key << sweep.vary[j].path << YAML::Value << sweep.vary[j].grid[idx[j]];
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace hribench::sweep
