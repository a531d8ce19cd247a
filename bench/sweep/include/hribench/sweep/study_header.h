// The head that a sweep file and a search file share: `name`, the base scenario (`base:
// FILE` or `scenario:` inline, with the `base` an expanded file remembers), `algorithms`
// and `seed`. Both readers call read_study_header, so the two kinds of file spell and check
// these keys alike (docs/sweeps.md, docs/search.md); read_study does the checks of the file
// as a whole that come before them, and for_each_vary_key the checks of `vary`'s keys.
#ifndef HRIBENCH_SWEEP_STUDY_HEADER_H_
#define HRIBENCH_SWEEP_STUDY_HEADER_H_

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/controller/algorithms.h"
#include "hribench/core/scenario.h"
#include "hribench/core/strict_yaml.h"

namespace hribench::sweep {

/// A position in a study file, 1-based; 0 when unknown.
struct FileMark {
  int line = 0;    ///< 1-based line.
  int column = 0;  ///< 1-based column.
};

/// Where node `n` is written; {} for a node with no place in the file (built in code, or
/// an absent key's).
FileMark file_mark(const YAML::Node& n);

/// The keys every study file (sweep, search) has, read and checked.
struct StudyHeader {
  std::string name;          ///< name: a file-name-safe label of the study.
  std::string base;          ///< base: as written; empty when the scenario is inline.
  core::Scenario scenario;   ///< The base scenario, valid.
  YAML::Node scenario_node;  ///< scenario_to_yaml(scenario): every key, defaults included.
  std::vector<controller::AlgorithmId> algorithms;  ///< algorithms: default the base's.
  uint64_t seed = 1;                                ///< seed: the study's root seed, default 1.
};

/// Reads the head of a study file from its top-level entries `e` (read from the map
/// `root` by `r`): `name` (required), exactly one of `base` (a scenario file relative to
/// `base_dir`) and `scenario` (inline; errors name `source`), `algorithms` (a non-empty
/// list without repeats) and `seed`. `what` names the file in a missing-name error ("the
/// sweep"). Throws core::InputError at the offending key.
StudyHeader read_study_header(const core::StrictReader& r, const core::YamlEntries& e,
                              const YAML::Node& root, const std::string& source,
                              const std::filesystem::path& base_dir, const char* what);

/// The one YAML document of the study file at `path`, a `kind` ("sweep", "search": the
/// word in errors); a null node when the file has none. Throws core::InputError when the
/// file cannot be read or holds a second document.
YAML::Node load_study_document(const std::string& path, const char* kind);

/// A study file's top level, read and checked.
struct StudyTop {
  core::YamlEntries entries;  ///< Its keys, each one of the kind's.
  StudyHeader header;         ///< Its head (read_study_header).
};

/// Reads the top level `root` of a study file of `kind` ("sweep", "search"): refuses an
/// empty file ("the sweep is empty") and one that is not a map ("a sweep must be a map,
/// got ..."), reads its entries, each one of `keys`, and its head (read_study_header,
/// base scenario files relative to `base_dir`; errors name r.source()).
StudyTop read_study(const core::StrictReader& r, const YAML::Node& root,
                    const std::filesystem::path& base_dir, const char* kind,
                    std::span<const std::string_view> keys);

/// Goes through the map `vary` of a study file in file order and hands every key and its
/// value to `read`, after refusing a key that is not a scalar ("a key in vary must be a
/// scenario path, got ...") and one given twice ("duplicate key 'PATH' in vary (first at
/// line N)"). What the value must be is `read`'s to check.
void for_each_vary_key(
    const core::StrictReader& r, const YAML::Node& vary,
    const std::function<void(const YAML::Node& key, const YAML::Node& value)>& read);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_STUDY_HEADER_H_
