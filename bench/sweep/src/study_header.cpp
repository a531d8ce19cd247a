// The shared head of sweep and search files (study_header.h).
#include "hribench/sweep/study_header.h"

#include <algorithm>

#include <fmt/format.h>

#include "hribench/core/scenario_yaml.h"

namespace hribench::sweep {

using core::describe;
using core::YamlEntry;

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

}  // namespace hribench::sweep
