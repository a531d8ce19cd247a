// Fuzz target: the sweep loader and its expansion. Any input must give a sweep or a
// core::InputError; `base:` resolves against the shipped scenarios/ folder, so seeds that
// name a shipped scenario load it. Sweeps of at most kMaxExpanded runs are also expanded.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "hribench/core/input_error.h"
#include "hribench/core/strict_yaml.h"
#include "hribench/sweep/expansion.h"
#include "hribench/sweep/spec.h"

namespace {
/// Larger sweeps are only parsed: expanding a million runs per input would starve the
/// fuzzer (the limit on runs itself is the loader's and is fuzzed here).
constexpr size_t kMaxExpanded = 2000;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::optional<YAML::Node> root =
        hribench::core::load_one_document(text, "fuzz.yaml", "sweep");
    const hribench::sweep::Sweep sw = hribench::sweep::parse_sweep(
        root.value_or(YAML::Node()), "fuzz.yaml", HRIBENCH_FUZZ_SCENARIOS_DIR);
    if (sw.num_runs() <= kMaxExpanded) hribench::sweep::expand_sweep(sw);
  } catch (const hribench::core::InputError&) {
  }
  return 0;
}
