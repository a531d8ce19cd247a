// The head that a sweep file and a search file share: `name`, the base scenario (`base:
// FILE` or `scenario:` inline, with the `base` an expanded file remembers), `algorithms`
// and `seed`. Both readers call read_study_header, so the two kinds of file spell and check
// these keys alike (docs/sweeps.md, docs/search.md).
#ifndef HRIBENCH_SWEEP_STUDY_HEADER_H_
#define HRIBENCH_SWEEP_STUDY_HEADER_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "hribench/controller/algorithms.h"
#include "hribench/core/scenario.h"
#include "hribench/core/strict_yaml.h"

namespace hribench::sweep {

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

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_STUDY_HEADER_H_
