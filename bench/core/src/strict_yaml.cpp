// Strict YAML reading shared by the scenario and sweep loaders.
#include "hribench/core/strict_yaml.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "hribench/core/text_input.h"

namespace hribench::core {
namespace {

/// Optimal-string-alignment edit distance, for "did you mean" hints.
size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

/// `text` without one leading '+' (YAML allows it, from_chars does not).
std::string_view without_plus(const std::string& text) {
  std::string_view digits(text);
  if (digits.size() > 1 && digits[0] == '+') digits.remove_prefix(1);
  return digits;
}

/// The most characters of a value that a message repeats: a 309-digit number or a long
/// string is cut to its first kEchoChars characters and "...".
constexpr size_t kEchoChars = 20;

/// `text` as a message repeats it.
std::string echo(const std::string& text) {
  if (text.size() <= kEchoChars) return text;
  return text.substr(0, kEchoChars) + "... (" + std::to_string(text.size()) + " characters)";
}

/// Records where each document starts (at its first node, else at its start), and
/// nothing else: enough to count documents and to point at the second one.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;  ///< Of each document handled.
  void OnDocumentStart(const YAML::Mark& mark) override {
    marks.push_back(mark);
    fresh_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (fresh_) marks.back() = mark;
    fresh_ = false;
  }
  bool fresh_ = false;
};

/// Most values a document may hold with its aliases expanded. An alias shares its node, so
/// a "billion laughs" file of nested aliases loads quickly, but every walk over it (the
/// checks, the expansion of a sweep, writing scenario.yaml) would visit each copy.
constexpr size_t kMaxExpandedNodes = 100000;

/// Counts the values of `n` with aliases expanded, up to `budget`; false when over it.
bool within_budget(const YAML::Node& n, size_t* budget) {
  if (*budget == 0) return false;
  --*budget;
  if (n.IsSequence()) {
    for (const YAML::Node& item : n) {
      if (!within_budget(item, budget)) return false;
    }
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      if (!within_budget(kv.first, budget) || !within_budget(kv.second, budget)) return false;
    }
  }
  return true;
}

/// Refuses a document that expands to more than kMaxExpandedNodes values.
void check_expanded_size(const YAML::Node& doc, const std::string& source, const char* what) {
  size_t budget = kMaxExpandedNodes;
  if (!within_budget(doc, &budget)) {
    throw YamlError(source, 0, 0,
                    fmt::format("the {} expands to more than {} values (aliases of aliases?); "
                                "write it out instead",
                                what, kMaxExpandedNodes));
  }
}

}  // namespace

std::string format_number(double v) {
  return fmt::format("{}", v);
}

bool is_quoted(const YAML::Node& n) {
  return n.Tag() == "!" || n.Tag() == "tag:yaml.org,2002:str";
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  switch (n.Type()) {
    case YAML::NodeType::Sequence:
      return fmt::format("a list of {}", n.size());
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Scalar:
      return is_quoted(n) ? fmt::format("the string \"{}\"", echo(n.Scalar()))
                          : fmt::format("'{}'", echo(n.Scalar()));
    default:
      return "nothing";
  }
}

std::string expected_list(std::string_view got, std::span<const std::string_view> names) {
  std::string list;
  std::string_view best;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const auto name : names) {
    if (!list.empty()) list += ", ";
    list += name;
    const size_t d = edit_distance(got, name);
    if (d < best_d) {
      best_d = d;
      best = name;
    }
  }
  std::string out = fmt::format("(expected: {})", list);
  // close: one edit, or at most half the length of the shorter name
  if (best_d <= 1 || 2 * best_d <= std::min(got.size(), best.size())) {
    out += fmt::format("; did you mean '{}'?", best);
  }
  return out;
}

bool is_valid_name(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.size() > 128) return false;
  return std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '.' || c == '_' || c == '-';
  });
}

std::vector<std::string_view> algorithm_names() {
  std::vector<std::string_view> names;
  for (uint8_t i = 0; i < controller::kNumAlgorithms; ++i) {
    names.emplace_back(controller::algorithm_name(static_cast<controller::AlgorithmId>(i)));
  }
  return names;
}

const YamlEntry* YamlEntries::find(std::string_view key) const {
  for (const auto& e : items) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

void StrictReader::fail(const YAML::Node& at, const std::string& message) const {
  const YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  if (mark.line < 0) throw YamlError(source_, 0, 0, message);
  throw YamlError(source_, mark.line + 1, mark.column + 1, message);
}

YamlEntries StrictReader::entries(const YamlValue& v, const char* what,
                                  std::span<const std::string_view> keys) const {
  YamlEntries e{v.where(), {}};
  if (v.node.IsNull()) return e;
  if (!v.node.IsMap()) {
    fail(v.where(), fmt::format("{} must be a map, got {}", v.name, describe(v.node)));
  }
  for (auto it = v.node.begin(); it != v.node.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: `it->` returns a temporary proxy
    if (!key.IsScalar()) {
      fail(key, fmt::format("a key in {} must be a name, got {}", what, describe(key)));
    }
    const std::string& name = key.Scalar();
    if (std::find(keys.begin(), keys.end(), name) == keys.end()) {
      fail(key, fmt::format("unknown key '{}' in {} {}", name, what, expected_list(name, keys)));
    }
    if (const YamlEntry* first = e.find(name)) {
      fail(key, fmt::format("duplicate key '{}' in {} (first at line {})", name, what,
                            first->value.key.Mark().line + 1));
    }
    e.items.push_back({name, {it->second, key, name}});
  }
  return e;
}

void StrictReader::fail_missing(const YamlEntries& e, std::string_view key,
                                const char* what) const {
  fail(e.map, fmt::format("missing required key '{}' in {}", key, what));
}

const std::string& StrictReader::scalar(const YamlValue& v, const char* kind) const {
  if (!v.node.IsScalar()) {
    fail(v.where(), fmt::format("{} must be {}, got {}", v.name, kind, describe(v.node)));
  }
  return v.node.Scalar();
}

double StrictReader::number(const YamlValue& v, const Range& range) const {
  const std::string& text = scalar(v, "a number");
  if (is_quoted(v.node)) {
    fail(v.node, fmt::format("{} must be a number, got {}", v.name, describe(v.node)));
  }
  // YAML's own spellings of infinity and NaN, then plain decimal or exponent notation
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan") {
    fail(v.node, fmt::format("{} must be a finite number, got {}", v.name, text));
  }
  const std::string_view digits = without_plus(text);
  // one sign at most: from_chars would read the "-1" of "+-1"
  const bool two_signs = digits.size() < text.size() && (digits[0] == '-' || digits[0] == '+');
  double x = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
  if (ec == std::errc::result_out_of_range) {
    fail(v.node, fmt::format("{} is out of the range of a double: {}", v.name, echo(text)));
  }
  if (ec != std::errc() || end != digits.data() + digits.size() || two_signs) {
    fail(v.node, fmt::format("{} must be a number, got '{}'", v.name, echo(text)));
  }
  if (!std::isfinite(x)) {
    fail(v.node, fmt::format("{} must be a finite number, got {}", v.name, echo(text)));
  }
  // report the violated end of the range
  if (const std::string why = out_of_range(v.name, x, echo(text), range); !why.empty()) {
    fail(v.node, why);
  }
  if (std::fabs(x) > kMaxMagnitude) {
    fail(v.node, fmt::format("{} must be between -{} and {} (no quantity the bench reads is "
                             "larger), got {}",
                             v.name, format_number(kMaxMagnitude), format_number(kMaxMagnitude),
                             echo(text)));
  }
  return x;
}

uint64_t StrictReader::count(const YamlValue& v, uint64_t lo, uint64_t hi) const {
  const std::string& text = scalar(v, "a non-negative integer");
  const std::string_view digits = without_plus(text);
  const bool all_digits = !digits.empty() && std::all_of(digits.begin(), digits.end(), [](char c) {
    return c >= '0' && c <= '9';
  });
  if (is_quoted(v.node) || !all_digits) {
    fail(v.node,
         fmt::format("{} must be a non-negative integer, got {}", v.name, describe(v.node)));
  }
  uint64_t x = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
  if (ec != std::errc() || x > hi) {
    fail(v.node, fmt::format("{} must be <= {}, got {}", v.name, hi, echo(text)));
  }
  if (x < lo) fail(v.node, fmt::format("{} must be >= {}, got {}", v.name, lo, echo(text)));
  return x;
}

sim::Vec2 StrictReader::point(const YamlValue& v, const Range& range) const {
  if (!v.node.IsSequence() || v.node.size() != 2) {
    fail(v.where(),
         fmt::format("{} must be a list of 2 numbers [x, y], got {}", v.name, describe(v.node)));
  }
  sim::Vec2 out;
  for (int i = 0; i < 2; ++i) {
    const YAML::Node& item = v.node[static_cast<size_t>(i)];
    out[i] = number({item, item, fmt::format("{}[{}]", v.name, i)}, range);
  }
  return out;
}

size_t StrictReader::choose(const YamlValue& v, std::span<const std::string_view> names,
                            const char* what) const {
  const std::string& text = scalar(v, "a name");
  const auto it = std::find(names.begin(), names.end(), text);
  if (it == names.end()) {
    fail(v.node, fmt::format("unknown {} '{}' {}", what, text, expected_list(text, names)));
  }
  return static_cast<size_t>(it - names.begin());
}

controller::AlgorithmId StrictReader::algorithm(const YamlValue& v) const {
  const std::string& text = scalar(v, "an algorithm name");
  controller::AlgorithmId id;
  if (!controller::find_algorithm(text.c_str(), &id)) {
    const std::vector<std::string_view> names = algorithm_names();
    fail(v.node, fmt::format("unknown algorithm '{}' {}", text, expected_list(text, names)));
  }
  return id;
}

void StrictReader::check_name(const YAML::Node& at, const std::string& name) const {
  if (!is_valid_name(name)) {
    fail(at, fmt::format("name must be 1 to 128 of the characters A-Z a-z 0-9 . _ - (it names "
                         "output directories), got '{}'",
                         name));
  }
}

YamlError syntax_error(const YAML::Exception& e, const std::string& source) {
  return YamlError(source, e.mark.line + 1, e.mark.column + 1,
                   fmt::format("YAML syntax error: {}", e.msg));
}

std::string read_yaml_file(const std::string& path, const char* what) {
  try {
    return read_text_file(path, kMaxYamlBytes, what);
  } catch (const InputError& e) {
    throw YamlError(e.file(), e.line(), e.column(), e.message());
  }
}

std::optional<YAML::Node> load_one_document(const std::string& text, const std::string& source,
                                            const char* what) {
  if (text.size() > kMaxYamlBytes) {
    throw YamlError(
        source, 0, 0,
        fmt::format("the {} is {} bytes; at most {} are read", what, text.size(), kMaxYamlBytes));
  }
  const std::string checked = [&] {
    try {
      return checked_text(text, source, what);
    } catch (const InputError& e) {
      throw YamlError(e.file(), e.line(), e.column(), e.message());
    }
  }();
  YAML::Node doc;
  std::optional<YAML::Mark> second;
  try {
    // Not YAML::LoadAll: yaml-cpp 0.7 loops for ever on a ',' at a document's top level
    // (each call makes an empty document without moving on), so at most two documents are
    // read: the first is the file, a second one is an error
    std::istringstream in(checked);
    YAML::Parser parser(in);
    DocumentStarts starts;
    if (!parser.HandleNextDocument(starts)) return std::nullopt;
    if (parser.HandleNextDocument(starts)) second = starts.marks.back();
    doc = YAML::Load(checked);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this is "bad file"
    throw YamlError(source, e.mark.line + 1, e.mark.column + 1,
                    fmt::format("lists and maps nest too deeply (more than {} levels; a {} "
                                "needs a few)",
                                e.depth() - 1, what));
  } catch (const YAML::Exception& e) {
    throw syntax_error(e, source);
  }
  if (second) {
    const bool stray_comma = second->pos >= 0 &&
                             static_cast<size_t>(second->pos) < checked.size() &&
                             checked[static_cast<size_t>(second->pos)] == ',';
    throw YamlError(
        source, second->line + 1, second->column + 1,
        stray_comma ? std::string("YAML syntax error: a ',' outside [a, list] or {a: map} "
                                  "(quote a text that holds one)")
                    : fmt::format("a {} file holds one YAML document, found a second one", what));
  }
  check_expanded_size(doc, source, what);
  return doc;
}

}  // namespace hribench::core
