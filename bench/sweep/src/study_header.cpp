// The shared head of sweep and search files (study_header.h).
#include "hribench/sweep/study_header.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include "hribench/core/scenario_yaml.h"

namespace hribench::sweep {

using core::describe;
using core::YamlEntry;

FileMark file_mark(const YAML::Node& n) {
  if (!n.IsDefined()) return {};
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

StudyHeader read_study_header(const core::StrictReader& r, const core::YamlEntries& e,
                              const YAML::Node& root, const std::string& source,
                              const std::filesystem::path& base_dir, const char* what) {
  StudyHeader h;
  const YamlEntry* name = e.find("name");
  if (name == nullptr) r.fail_missing(e, "name", what);
  h.name = r.scalar(name->value, "a string");
  r.check_name(name->value.where(), h.name);

  // the base scenario: a file, or inline
  const YamlEntry* base = e.find("base");
  const YamlEntry* inline_scenario = e.find("scenario");
  if ((base != nullptr) == (inline_scenario != nullptr)) {
    r.fail(base != nullptr ? base->value.where() : root,
           "give the base scenario as exactly one of `base: FILE` or `scenario: {...}`");
  }
  if (base != nullptr) {
    h.base = r.scalar(base->value, "a scenario file name");
    const std::filesystem::path file = base_dir / h.base;
    if (!std::filesystem::is_regular_file(file)) {
      r.fail(base->value.where(),
             fmt::format("base scenario '{}' not found (looked for {})", h.base, file.string()));
    }
    h.scenario = core::load_scenario_file(file.string());
  } else {
    const core::YamlValue& inline_value = inline_scenario->value;
    if (!inline_value.node.IsMap()) {
      r.fail(inline_value.where(),
             fmt::format("scenario must be a map, got {}", describe(inline_value.node)));
    }
    h.scenario = core::parse_scenario(inline_value.node, source);
    if (const YamlEntry* expanded = e.find("expanded"); expanded != nullptr) {
      // a missing key gives an invalid node, on which only IsDefined() is safe
      const YAML::Node& x = expanded->value.node;
      if (x.IsMap() && x["base"].IsDefined() && x["base"].IsScalar()) h.base = x["base"].Scalar();
    }
  }
  h.scenario_node = core::scenario_to_yaml(h.scenario);

  if (const YamlEntry* a = e.find("algorithms"); a != nullptr) {
    const YAML::Node& list = a->value.node;
    if (!list.IsSequence() || list.size() == 0) {
      r.fail(a->value.where(),
             fmt::format("algorithms must be a non-empty list of algorithm names, got {}",
                         describe(list)));
    }
    for (size_t i = 0; i < list.size(); ++i) {
      const YAML::Node item = list[i];
      const controller::AlgorithmId id =
          r.algorithm({item, item, fmt::format("algorithms[{}]", i)});
      if (std::find(h.algorithms.begin(), h.algorithms.end(), id) != h.algorithms.end()) {
        r.fail(item, fmt::format("algorithm '{}' is listed twice", item.Scalar()));
      }
      h.algorithms.push_back(id);
    }
  } else {
    h.algorithms.push_back(h.scenario.robot.algorithm);
  }

  if (const YamlEntry* s = e.find("seed"); s != nullptr) h.seed = r.count(s->value);
  return h;
}

YAML::Node load_study_document(const std::string& path, const char* kind) {
  const std::string text = core::read_yaml_file(path, kind);
  // a second document was ignored; it is refused as in a scenario file
  return core::load_one_document(text, path, kind).value_or(YAML::Node());
}

StudyTop read_study(const core::StrictReader& r, const YAML::Node& root,
                    const std::filesystem::path& base_dir, const char* kind,
                    std::span<const std::string_view> keys) {
  const std::string what = fmt::format("the {}", kind);
  if (!root.IsDefined() || root.IsNull()) r.fail(root, fmt::format("{} is empty", what));
  if (!root.IsMap()) r.fail(root, fmt::format("a {} must be a map, got {}", kind, describe(root)));
  StudyTop top;
  top.entries = r.entries({root, root, what}, what.c_str(), keys);
  top.header = read_study_header(r, top.entries, root, r.source(), base_dir, what.c_str());
  return top;
}

void for_each_vary_key(
    const core::StrictReader& r, const YAML::Node& vary,
    const std::function<void(const YAML::Node& key, const YAML::Node& value)>& read) {
  std::vector<std::pair<std::string, int>> earlier;  // path, line
  for (auto it = vary.begin(); it != vary.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: `it->` returns a temporary proxy
    if (!key.IsScalar()) {
      r.fail(key, fmt::format("a key in vary must be a scenario path, got {}", describe(key)));
    }
    for (const auto& [path, line] : earlier) {
      if (path == key.Scalar()) {
        r.fail(key, fmt::format("duplicate key '{}' in vary (first at line {})", path, line));
      }
    }
    earlier.emplace_back(key.Scalar(), file_mark(key).line);
    read(key, it->second);
  }
}

}  // namespace hribench::sweep
