// Strict YAML input, shared by the scenario and the sweep loaders so that their messages
// read alike: reading a node as a number (with its valid range), a count, a string, a point
// or a name from a list; describing a node for "got ..."; the unknown- and duplicate-key
// check of a map; and the error at a node's position.
//
// Messages name the value and say what it must be: "speed_mps must be > 0, got -0.5",
// "unknown key 'sped_mps' in a path leg (expected: go, speed_mps, wait_s); did you mean
// 'speed_mps'?". The position (file, 1-based line and column) is the error's, not the text's.
#ifndef HRIBENCH_CORE_STRICT_YAML_H_
#define HRIBENCH_CORE_STRICT_YAML_H_

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/controller/algorithms.h"
#include "hribench/core/input_error.h"
#include "hribench/sim/geometry.h"

namespace hribench::core {

/// A YAML input file (a scenario, a sweep) that its schema does not allow.
class YamlError : public InputError {
 public:
  using InputError::InputError;
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Valid interval of a number; each end open or closed, infinite ends allowed.
struct Range {
  double lo = -kInf;  ///< Lower end.
  double hi = kInf;   ///< Upper end.
  bool lo_open = false;
  bool hi_open = false;
  /// Unit ("m", "" for none) and reason of a plausible range (core/plausible_ranges.h),
  /// said in messages; nullptr for a bare range.
  const char* unit = nullptr;
  const char* why = nullptr;
  /// Whether x lies in the range (NaN never does).
  constexpr bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
};
/// Largest magnitude of any number read, whatever its range: 1e9 is beyond every
/// quantity of a scenario or sweep (in m, s, deg, ...), and bounding it keeps 1e308 out of
/// the geometry, where its square overflows.
inline constexpr double kMaxMagnitude = 1e9;
/// Any finite number (of magnitude at most kMaxMagnitude, as every number).
inline constexpr Range kAnyFinite{};
/// (0, hi]
constexpr Range positive_up_to(double hi) {
  return {0.0, hi, true, false};
}
/// [lo, hi]
constexpr Range closed(double lo, double hi) {
  return {lo, hi, false, false};
}
/// (lo, hi)
constexpr Range open(double lo, double hi) {
  return {lo, hi, true, true};
}

/// The range as an interval: "[0.001, 3600]", "(0, 180)", "(-inf, 5]".
std::string range_text(const Range& range);

/// Why `x` (written `got` in the file) is outside `range`, naming the violated end and,
/// for a plausible range, the whole range and its reason: "speed_mps must be > 0, got -1"
/// or "duration_s must be >= 0.001, got 1e-07 (valid: [0.001, 3600] s: at least ...)".
/// Empty when x lies in the range.
std::string out_of_range(std::string_view name, double x, std::string_view got, const Range& range);

/// Shortest text that reads back as the same double.
std::string format_number(double v);

/// Whether a scalar was written as a string: quoted, or tagged !!str.
bool is_quoted(const YAML::Node& n);

/// What a node holds, for "got ..." in messages: "a list of 3", "a map", "'abc'", "the
/// string \"20\"" (quoted), "nothing" (null or absent).
std::string describe(const YAML::Node& n);

/// "(expected: a, b, c)" plus "; did you mean 'b'?" when one of `names` is close to `got`.
std::string expected_list(std::string_view got, std::span<const std::string_view> names);

/// Whether `name` may name a scenario or sweep: 1 to 128 of A-Z a-z 0-9 . _ - and not "."
/// or "..". Names become output folders and figure titles, so nothing else is allowed.
bool is_valid_name(const std::string& name);

/// Names of the registered algorithms, in the order of controller::AlgorithmId.
std::vector<std::string_view> algorithm_names();

/// A value to read: its node, the key it came under (where a null value is reported) and
/// its name in messages ("speed_mps", "start[1]").
struct YamlValue {
  YAML::Node node;   ///< The value; null when the key has nothing after it.
  YAML::Node key;    ///< Its key (the value itself for a list item).
  std::string name;  ///< Its name in messages.
  /// The node an error about this value points at.
  const YAML::Node& where() const { return node.IsNull() ? key : node; }
};

/// One key of a map.
struct YamlEntry {
  std::string key;  ///< The key's text.
  YamlValue value;  ///< Its value, named by the key.
};

/// The keys of one map, checked against the allowed names.
struct YamlEntries {
  YAML::Node map;                ///< The map, or the key of an empty/absent section.
  std::vector<YamlEntry> items;  ///< In file order.
  /// The entry of `key`, or nullptr when it is absent.
  const YamlEntry* find(std::string_view key) const;
};

/// Reads nodes of one file strictly; every failure is a YamlError at the node's position in
/// `source` (no position for a node built in code).
class StrictReader {
 public:
  /// `source` names the file in errors.
  explicit StrictReader(std::string source) : source_(std::move(source)) {}
  /// The file errors name.
  const std::string& source() const { return source_; }

  /// Throws YamlError(source, the node's line and column, message).
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;

  /// Checks that v is a map (null counts as empty) of unique scalar keys, each one of
  /// `keys`; `what` names the map in messages ("a path leg", "the sweep").
  YamlEntries entries(const YamlValue& v, const char* what,
                      std::span<const std::string_view> keys) const;
  /// Fails with "missing required key 'KEY' in WHAT" at the map.
  [[noreturn]] void fail_missing(const YamlEntries& e, std::string_view key,
                                 const char* what) const;

  /// A scalar's text; fails with "NAME must be KIND, got ..." for anything else.
  const std::string& scalar(const YamlValue& v, const char* kind) const;
  /// A finite, unquoted number in `range` and of magnitude at most kMaxMagnitude; a
  /// failure names the violated end of the range.
  double number(const YamlValue& v, const Range& range = kAnyFinite) const;
  /// A non-negative integer in [lo, hi].
  uint64_t count(const YamlValue& v, uint64_t lo = 0,
                 uint64_t hi = std::numeric_limits<uint64_t>::max()) const;
  /// A point [x, y]: a list of 2 numbers, each in `range`.
  sim::Vec2 point(const YamlValue& v, const Range& range = kAnyFinite) const;
  /// One of `names`, as an index; `what` names the kind ("arm_mapping").
  size_t choose(const YamlValue& v, std::span<const std::string_view> names,
                const char* what) const;
  /// A registered algorithm's name.
  controller::AlgorithmId algorithm(const YamlValue& v) const;
  /// Fails at `at` unless is_valid_name(name).
  void check_name(const YAML::Node& at, const std::string& name) const;

 private:
  std::string source_;
};

/// The error for a YAML syntax error at its position: "YAML syntax error: ...".
YamlError syntax_error(const YAML::Exception& e, const std::string& source);

/// The text of a YAML input file; a directory or a file that cannot be read is a YamlError
/// without a position ("cannot open the WHAT: REASON"); `what` is "scenario", "sweep".
std::string read_yaml_file(const std::string& path, const char* what);

/// The one YAML document of `text`, nullopt when it holds none. A syntax error, or a second
/// document ("a WHAT file holds one YAML document, found a second one", at the second), is a
/// YamlError in `source`; `what` is "scenario", "sweep".
std::optional<YAML::Node> load_one_document(const std::string& text, const std::string& source,
                                            const char* what);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_STRICT_YAML_H_
