// Sweep files: reading, checking and expanding into validated scenarios.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "hribench/core/scenario_yaml.h"
#include "hribench/core/version.h"
#include "hribench/io/files.h"
#include "hribench/sweep/spec.h"
#include "hribench/sweep/stats.h"

namespace hribench::sweep {
namespace {

constexpr std::string_view kSweepKeys[] = {"name",           "base", "scenario", "algorithms",
                                           "runs_per_point", "seed", "vary",     "expanded"};
constexpr std::string_view kKindKeys[] = {"grid", "uniform", "around", "radius_m"};
/// Salt of the streams that draw uniform/around values, so they never coincide with the
/// run seeds (which derive from the bare sweep seed).
constexpr uint64_t kDrawSalt = 0x5eed'd4a3'0f5a'11edULL;
constexpr int kMaxRunsPerPoint = 1'000'000;
constexpr size_t kMaxRuns = 100'000'000;

FileMark mark_of(const YAML::Node& n) {
  if (!n.IsDefined()) return {};
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

[[noreturn]] void fail(const std::string& source, FileMark at, const std::string& message) {
  throw core::ScenarioError(source, at.line, at.column, message);
}

[[noreturn]] void fail(const std::string& source, const YAML::Node& at,
                       const std::string& message) {
  fail(source, mark_of(at), message);
}

std::string list_of(std::span<const std::string_view> names) {
  std::string out;
  for (const auto n : names) out += fmt::format("{}{}", out.empty() ? "" : ", ", n);
  return out;
}

bool is_quoted(const YAML::Node& n) {
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}

double read_number(const std::string& source, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar() || is_quoted(n)) fail(source, n, fmt::format("{} must be a number", what));
  const std::string& text = n.Scalar();
  std::string_view digits(text);
  if (digits.size() > 1 && digits[0] == '+') digits.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(v)) {
    fail(source, n, fmt::format("{} must be a finite number, got '{}'", what, text));
  }
  return v;
}

uint64_t read_count(const std::string& source, const YAML::Node& n, const std::string& what,
                    uint64_t lo, uint64_t hi) {
  const std::string text = n.IsScalar() && !is_quoted(n) ? n.Scalar() : std::string();
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi) {
    fail(source, n,
         fmt::format("{} must be a whole number in [{}, {}], got {}", what, lo, hi,
                     n.IsScalar() ? "'" + n.Scalar() + "'" : std::string("a non-scalar")));
  }
  return v;
}

/// One step of a scenario path: a key or a list index.
struct Step {
  bool is_index = false;
  std::string key;
  size_t index = 0;
};

/// Splits "humans[0].path[1].speed_mps"; nullopt with `why` set when malformed.
std::optional<std::vector<Step>> split_path(const std::string& path, std::string* why) {
  std::vector<Step> steps;
  size_t i = 0;
  const auto is_name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  while (i < path.size()) {
    if (!steps.empty()) {
      if (path[i] != '.') {
        *why = fmt::format("expected '.' or '[' at character {}", i + 1);
        return std::nullopt;
      }
      ++i;
    }
    const size_t start = i;
    while (i < path.size() && is_name_char(path[i])) ++i;
    if (i == start) {
      *why = fmt::format("expected a key name at character {}", i + 1);
      return std::nullopt;
    }
    steps.push_back({false, path.substr(start, i - start), 0});
    while (i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      size_t index = 0;
      const char* first = path.data() + i + 1;
      const char* last = close == std::string::npos ? first : path.data() + close;
      const auto [end, ec] = std::from_chars(first, last, index);
      if (close == std::string::npos || close == i + 1 || ec != std::errc() || end != last) {
        *why = fmt::format("expected a list index like [0] at character {}", i + 1);
        return std::nullopt;
      }
      steps.push_back({true, "", index});
      i = close + 1;
    }
  }
  if (steps.empty()) {
    *why = "the path is empty";
    return std::nullopt;
  }
  return steps;
}

std::string describe(const YAML::Node& n) {
  if (n.IsMap()) return "a section";
  if (n.IsSequence()) return fmt::format("a list of {}", n.size());
  if (n.IsScalar()) return fmt::format("the value '{}'", n.Scalar());
  return "empty";
}

/// Sets `value` at `steps` in `root` (a copy owned by the caller), creating map keys that
/// are missing; returns an error message, or "" on success.
std::string apply_path(YAML::Node root, const std::vector<Step>& steps, const YAML::Node& value) {
  YAML::Node cur;
  cur.reset(root);
  std::string where;
  for (size_t i = 0; i < steps.size(); ++i) {
    const Step& s = steps[i];
    const bool last = i + 1 == steps.size();
    if (!s.is_index) {
      if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);
      if (!cur.IsMap()) {
        return fmt::format("'{}' is {}, which has no key '{}'", where, describe(cur), s.key);
      }
      where += (where.empty() ? "" : ".") + s.key;
      if (last) {
        cur[s.key] = value;
        return "";
      }
      if (!cur[s.key].IsDefined() || cur[s.key].IsNull()) {
        cur[s.key] = YAML::Node(YAML::NodeType::Map);
      }
      YAML::Node next = cur[s.key];
      cur.reset(next);
    } else {
      if (!cur.IsSequence()) {
        return fmt::format("'{}' is {}, not a list, so [{}] does not exist", where, describe(cur),
                           s.index);
      }
      if (s.index >= cur.size()) {
        return fmt::format("index [{}] is past the end of '{}', which has {} item(s)", s.index,
                           where, cur.size());
      }
      where += fmt::format("[{}]", s.index);
      if (last) {
        cur[s.index] = value;
        return "";
      }
      YAML::Node next = cur[s.index];
      cur.reset(next);
    }
  }
  return "";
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

VarySpec read_vary_entry(const std::string& source, const YAML::Node& key,
                         const YAML::Node& value) {
  VarySpec v;
  v.path = key.Scalar();
  v.key_mark = mark_of(key);
  v.value_mark = mark_of(value.IsNull() ? key : value);
  std::string why;
  if (!split_path(v.path, &why)) {
    fail(source, key, fmt::format("vary: bad scenario path '{}': {}", v.path, why));
  }
  if (v.path == "name" || v.path == "seed" || v.path == "robot.algorithm") {
    fail(source, key,
         fmt::format("vary: '{}' cannot be varied: {}", v.path,
                     v.path == "seed"   ? "run seeds derive from the sweep's `seed`"
                     : v.path == "name" ? "the scenario name labels every run of the sweep"
                                        : "list the algorithms under `algorithms:` instead"));
  }
  if (!value.IsMap()) {
    fail(source, value.IsNull() ? key : value,
         fmt::format("vary '{}' must be a map with one of: grid, uniform, around", v.path));
  }
  std::optional<YAML::Node> kind_node, radius_node;
  std::string kind;
  for (auto it = value.begin(); it != value.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
    if (std::find(std::begin(kKindKeys), std::end(kKindKeys), k) == std::end(kKindKeys)) {
      fail(
          source, it->first,
          fmt::format("vary '{}': unknown key '{}' (expected: {})", v.path, k, list_of(kKindKeys)));
    }
    if (k == "radius_m") {
      radius_node = it->second;
    } else {
      if (kind_node) {
        fail(source, it->first,
             fmt::format("vary '{}': give one of grid, uniform, around, not both {} and {}", v.path,
                         kind, k));
      }
      kind = k;
      kind_node = it->second;
    }
  }
  if (!kind_node) {
    fail(source, value, fmt::format("vary '{}' needs one of: grid, uniform, around", v.path));
  }
  const YAML::Node& spec = *kind_node;
  if (radius_node && kind != "around") {
    fail(source, *radius_node, fmt::format("vary '{}': radius_m goes with around", v.path));
  }
  if (kind == "grid") {
    v.kind = VaryKind::kGrid;
    if (!spec.IsSequence() || spec.size() == 0) {
      fail(source, spec, fmt::format("vary '{}': grid must be a non-empty list", v.path));
    }
    for (const auto& item : spec) {
      v.grid.push_back(YAML::Clone(item));
      v.grid_marks.push_back(mark_of(item));
    }
  } else if (kind == "uniform") {
    v.kind = VaryKind::kUniform;
    if (!spec.IsSequence() || spec.size() != 2) {
      fail(source, spec, fmt::format("vary '{}': uniform must be [lo, hi]", v.path));
    }
    v.lo = read_number(source, spec[0], "uniform: lo");
    v.hi = read_number(source, spec[1], "uniform: hi");
    if (v.hi < v.lo) fail(source, spec, fmt::format("vary '{}': uniform needs lo <= hi", v.path));
  } else {
    v.kind = VaryKind::kAround;
    if (!spec.IsSequence() || spec.size() != 2) {
      fail(source, spec, fmt::format("vary '{}': around must be a point [x, y]", v.path));
    }
    v.center_x = read_number(source, spec[0], "around: x");
    v.center_y = read_number(source, spec[1], "around: y");
    if (!radius_node) {
      fail(source, value, fmt::format("vary '{}': around needs radius_m", v.path));
    }
    v.radius_m = read_number(source, *radius_node, "radius_m");
    if (!(v.radius_m > 0.0)) {
      fail(source, *radius_node, fmt::format("vary '{}': radius_m must be > 0", v.path));
    }
  }
  return v;
}

/// Why applying `value` alone at entry `v` makes the base scenario invalid (nullopt: it
/// does not), and whether the fault is the path (an unknown key) rather than the value.
struct Fault {
  std::string message;
  bool in_path = false;
};

std::optional<Fault> check_alone(const Sweep& sweep, const std::vector<Step>& steps,
                                 const YAML::Node& value) {
  YAML::Node node = YAML::Clone(sweep.scenario_node);
  const std::string why = apply_path(node, steps, value);
  if (!why.empty()) return Fault{why, true};
  try {
    core::parse_scenario(node, sweep.source);
  } catch (const core::ScenarioError& e) {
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
  return num_replicates() * algorithms.size();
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

Sweep load_sweep_file(const std::string& path) {
  const std::optional<std::string> text = io::read_file(path);
  if (!text) throw core::ScenarioError(path, 0, 0, "cannot open the sweep file");
  YAML::Node root;
  try {
    root = YAML::Load(*text);
  } catch (const YAML::Exception& e) {
    throw core::ScenarioError(path, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
  return parse_sweep(root, path, std::filesystem::path(path).parent_path());
}

Sweep parse_sweep(const YAML::Node& root, const std::string& source,
                  const std::filesystem::path& base_dir) {
  Sweep sw;
  sw.source = source;
  if (!root.IsMap()) fail(source, root, "a sweep file must be a map (name, base, vary, ...)");
  // an absent key stays an undefined node (a default YAML::Node is a defined null)
  std::vector<YAML::Node> keys(std::size(kSweepKeys), YAML::Node(YAML::NodeType::Undefined));
  std::vector<bool> present(std::size(kSweepKeys), false);
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : "";
    const auto found = std::find(std::begin(kSweepKeys), std::end(kSweepKeys), k);
    if (found == std::end(kSweepKeys)) {
      fail(source, it->first,
           fmt::format("unknown key '{}' in the sweep (expected: {})", k, list_of(kSweepKeys)));
    }
    const size_t at = static_cast<size_t>(found - std::begin(kSweepKeys));
    if (present[at]) fail(source, it->first, fmt::format("duplicate key '{}'", k));
    present[at] = true;
    YAML::Node& slot = keys[at];
    slot.reset(it->second);
    if (it->second.IsNull()) slot.reset(it->first);  // a null value is reported at its key
  }
  const auto get = [&](std::string_view k) -> const YAML::Node& {
    return keys[static_cast<size_t>(std::find(std::begin(kSweepKeys), std::end(kSweepKeys), k) -
                                    std::begin(kSweepKeys))];
  };

  const YAML::Node& name = get("name");
  if (!name.IsDefined()) fail(source, root, "missing required key 'name' in the sweep");
  if (!name.IsScalar() || name.Scalar().empty() || root["name"].IsNull()) {
    fail(source, name, "name must be a non-empty string");
  }
  if (!core::is_valid_name(name.Scalar())) {
    fail(source, name,
         fmt::format("name must be 1 to 128 of the characters A-Z a-z 0-9 . _ - (it names "
                     "the output directory), got '{}'",
                     name.Scalar()));
  }
  sw.name = name.Scalar();

  // the base scenario: a file, or inline
  const YAML::Node& base = get("base");
  const YAML::Node& inline_scenario = get("scenario");
  if (base.IsDefined() == inline_scenario.IsDefined()) {
    fail(source, base.IsDefined() ? base : root,
         "give the base scenario as exactly one of `base: FILE` or `scenario: {...}`");
  }
  if (base.IsDefined()) {
    if (!base.IsScalar() || root["base"].IsNull()) {
      fail(source, base, "base must be a scenario file name");
    }
    sw.base = base.Scalar();
    const std::filesystem::path file = base_dir / sw.base;
    if (!std::filesystem::is_regular_file(file)) {
      fail(source, base,
           fmt::format("base scenario '{}' not found (looked for {})", sw.base, file.string()));
    }
    sw.scenario = core::load_scenario_file(file.string());
  } else {
    sw.scenario = core::parse_scenario(inline_scenario, source);
    // a missing key gives an invalid node, on which only IsDefined() is safe
    const YAML::Node& expanded = get("expanded");
    if (expanded.IsDefined() && expanded.IsMap() && expanded["base"].IsDefined() &&
        expanded["base"].IsScalar()) {
      sw.base = expanded["base"].Scalar();
    }
  }
  sw.scenario_node = core::scenario_to_yaml(sw.scenario);

  if (const YAML::Node& a = get("algorithms"); a.IsDefined()) {
    if (!a.IsSequence() || a.size() == 0) {
      fail(source, a, "algorithms must be a non-empty list of algorithm names");
    }
    for (const auto& item : a) {
      controller::AlgorithmId id;
      const std::string n = item.IsScalar() ? item.Scalar() : "";
      if (!controller::find_algorithm(n.c_str(), &id)) {
        std::string known;
        for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
          known += fmt::format("{}{}", i ? ", " : "",
                               controller::algorithm_name(static_cast<controller::AlgorithmId>(i)));
        }
        fail(source, item, fmt::format("unknown algorithm '{}' (known: {})", n, known));
      }
      if (std::find(sw.algorithms.begin(), sw.algorithms.end(), id) != sw.algorithms.end()) {
        fail(source, item, fmt::format("algorithm '{}' is listed twice", n));
      }
      sw.algorithms.push_back(id);
    }
  } else {
    sw.algorithms.push_back(sw.scenario.robot.algorithm);
  }

  if (const YAML::Node& r = get("runs_per_point"); r.IsDefined()) {
    sw.runs_per_point =
        static_cast<int>(read_count(source, r, "runs_per_point", 1, kMaxRunsPerPoint));
  }
  if (const YAML::Node& s = get("seed"); s.IsDefined()) {
    sw.seed = read_count(source, s, "seed", 0, UINT64_MAX);
  }

  if (const YAML::Node& vary = get("vary"); vary.IsDefined() && !root["vary"].IsNull()) {
    if (!vary.IsMap()) fail(source, vary, "vary must be a map of scenario paths");
    for (auto it = vary.begin(); it != vary.end(); ++it) {
      if (!it->first.IsScalar()) fail(source, it->first, "a vary key must be a scenario path");
      for (const auto& earlier : sw.vary) {
        if (earlier.path == it->first.Scalar()) {
          fail(source, it->first,
               fmt::format("vary '{}' is given twice (first at line {})", earlier.path,
                           earlier.key_mark.line));
        }
      }
      sw.vary.push_back(read_vary_entry(source, it->first, it->second));
    }
  }
  if (sw.num_points() > kMaxRuns || sw.num_runs() > kMaxRuns) {
    fail(source, root, fmt::format("the sweep has more than {} runs", kMaxRuns));
  }
  return sw;
}

std::vector<Replicate> expand_sweep(const Sweep& sweep) {
  std::vector<std::vector<Step>> steps;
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
      rep.seed = replicate_seed(sweep.seed, out.size());
      if (!random && r > 0) {
        // grid-only: every repetition of a point is the same scenario with its own seed
        const Replicate& first = out[out.size() - r];
        rep.values = first.values;
        rep.scenario = first.scenario;
        rep.scenario.seed = rep.seed;
        out.push_back(std::move(rep));
        continue;
      }
      SplitMix64 rng(derive_seed(derive_seed(sweep.seed ^ kDrawSalt, p), r));
      std::vector<YAML::Node> values;
      for (const auto& v : sweep.vary) {
        values.push_back(v.kind == VaryKind::kGrid ? v.grid[idx[values.size()]] : draw(v, rng));
        rep.values.push_back(value_cell(values.back()));
      }
      YAML::Node node = YAML::Clone(sweep.scenario_node);
      for (size_t j = 0; j < values.size(); ++j) {
        if (std::string why = apply_path(node, steps[j], YAML::Clone(values[j])); !why.empty()) {
          fail(sweep.source, sweep.vary[j].key_mark,
               fmt::format("vary '{}': {}", sweep.vary[j].path, why));
        }
      }
      try {
        rep.scenario = core::parse_scenario(node, sweep.source);
      } catch (const core::ScenarioError& e) {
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
      rep.scenario.source = sweep.base.empty() ? sweep.source : sweep.base;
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
      slash == 0 || slash + 1 == text.size() || s.index < 1 || s.count < 1 || s.index > s.count) {
    return std::nullopt;
  }
  return s;
}

std::string sweep_expanded_yaml(const Sweep& sweep, const Shard& shard) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << sweep.name;
  e << YAML::Key << "seed" << YAML::Value << sweep.seed;
  e << YAML::Key << "runs_per_point" << YAML::Value << sweep.runs_per_point;
  e << YAML::Key << "algorithms" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (auto a : sweep.algorithms) e << controller::algorithm_name(a);
  e << YAML::EndSeq;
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
  e << YAML::Key << "scenario" << YAML::Value << sweep.scenario_node;
  e << YAML::Key << "expanded" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "note" << YAML::Value
    << "written by hribench; ignored when this file is read back as a sweep, except base";
  e << YAML::Key << "version" << YAML::Value << core::kVersion;
  e << YAML::Key << "base" << YAML::Value << sweep.base;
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
