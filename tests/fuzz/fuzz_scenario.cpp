// Fuzz target: the scenario loader (strict YAML in, Scenario out). Any input must give a
// scenario or a core::InputError; anything else (another exception, a crash, a sanitizer
// report, a hang) is a defect. A scenario read is written back and must read again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "hribench/core/input_error.h"
#include "hribench/core/scenario_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  hribench::core::Scenario s;
  try {
    s = hribench::core::parse_scenario_text(text, "fuzz.yaml");
  } catch (const hribench::core::InputError&) {
    return 0;
  }
  // what the bench writes of a valid scenario (scenario.yaml of a run) reads back
  try {
    hribench::core::parse_scenario_text(hribench::core::scenario_to_yaml_text(s), "again.yaml");
  } catch (const hribench::core::InputError&) {
    std::abort();
  }
  return 0;
}
