// Fuzz target: reading a sweep's results.csv back (merge and resume), for the sweep of
// results_sweep.yaml (2 grid points x 2 runs x 2 algorithms, a drawn value too). Any input
// must give rows or a ResultsError, both with and without a torn last row allowed; a file
// read is written again and must be the bytes that were read.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "hribench/sweep/results.h"
#include "hribench/sweep/spec.h"

namespace {
const hribench::sweep::Sweep& fuzz_sweep() {
  static const hribench::sweep::Sweep sw =
      hribench::sweep::load_sweep_file(HRIBENCH_FUZZ_DIR "/results_sweep.yaml");
  return sw;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool allow_torn : {false, true}) {
    try {
      const hribench::sweep::ResultsFile f =
          hribench::sweep::parse_results_text(text, "results.csv", fuzz_sweep(), allow_torn);
      // the rows read are the bytes read: what merge and resume rely on
      // (when they are in run order: results_csv_text sorts them)
      const bool in_order =
          std::is_sorted(f.rows.begin(), f.rows.end(),
                         [](const auto& a, const auto& b) { return a.run_id < b.run_id; });
      if (f.good_bytes > 0 && in_order &&
          hribench::sweep::results_csv_text(fuzz_sweep(), f.rows) != text.substr(0, f.good_bytes)) {
        std::abort();
      }
    } catch (const hribench::sweep::ResultsError&) {
    }
  }
  return 0;
}
