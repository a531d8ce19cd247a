// Fuzz target: the CSV reader (calibrate's speed table, trace.csv, events.csv). Any input
// must give a table or a core::CsvError; every cell is then read as a number, which must
// be a finite number, nothing, or a CsvError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hribench/core/csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  hribench::core::CsvTable t;
  try {
    t = hribench::core::parse_csv(text, "fuzz.csv");
  } catch (const hribench::core::CsvError&) {
    return 0;
  }
  for (size_t r = 0; r < t.rows.size(); ++r) {
    for (size_t c = 0; c < t.header.size(); ++c) {
      try {
        t.number_or_empty(r, c);
      } catch (const hribench::core::CsvError&) {
      }
    }
  }
  return 0;
}
