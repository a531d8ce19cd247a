// Reading a run directory back: summary.json and events.csv (trace.csv has its one reader,
// read_trace_csv, in trace.h), and read_run_dir, which reads all three and checks them
// against each other. `figures`, `compare` and the replay page read run directories through
// read_run_dir, so a file is refused with one message wherever it is read.
#ifndef HRIBENCH_CORE_RUN_DIR_READER_H_
#define HRIBENCH_CORE_RUN_DIR_READER_H_

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hribench/core/input_error.h"
#include "hribench/core/trace.h"

namespace hribench::core {

/// A run directory's file that cannot be read as what it should be: "FILE[:LINE:COL]: ...".
class RunDirError : public InputError {
 public:
  using InputError::InputError;
};

/// One row of events.csv: an actuator command change.
struct EventRow {
  double t_s = 0.0;      ///< When, s (events.csv prints µs).
  std::string actuator;  ///< "arm" or "base".
  std::string command;   ///< Arm "S1/S2" in degrees ("90/90" upright); base a primitive
                         ///< ("+N"), "stop" or "D1/D2/D3".
  std::string t_text;    ///< t_s exactly as events.csv prints it.
};

/// DIR/summary.json as a JSON object, keys in file order. Throws RunDirError when the file
/// cannot be read ("cannot be read (is this a run directory?)"), is not JSON (with the line
/// and column of the fault) or is not an object.
nlohmann::ordered_json read_summary_json(const std::filesystem::path& path);

/// DIR/events.csv (columns t_s, actuator, command). Throws RunDirError when it cannot be
/// read and core::CsvError for a malformed table or an actuator other than arm and base.
std::vector<EventRow> read_events_csv(const std::filesystem::path& path);

/// The files of a run directory that its readers (figures, compare, the replay page) share.
struct RunDirFiles {
  nlohmann::ordered_json summary;  ///< DIR/summary.json (read_summary_json), keys in file order.
  std::vector<TraceRow> trace;     ///< DIR/trace.csv (read_trace_csv), as printed.
  std::vector<EventRow> events;    ///< DIR/events.csv (read_events_csv).
};

/// Reads DIR/summary.json, DIR/trace.csv and DIR/events.csv, in that order, and refuses a
/// trace that ends before summary.json's duration_s (check_trace_reaches_end; a summary
/// without a numeric duration_s is not checked). Throws RunDirError for a DIR that does not
/// exist ("no such run directory") or is not a directory ("not a run directory"), for a
/// missing summary.json or events.csv ("cannot be read (is this a run directory?)") or
/// trace.csv ("cannot be read (is this a run directory of a traced run?)") and a malformed
/// summary.json; core::CsvError "FILE:LINE:COL: ..." for a malformed or cut trace.csv or
/// events.csv. What a reader needs beyond that (keys of the summary, a number of rows) it
/// checks itself.
RunDirFiles read_run_dir(const std::filesystem::path& dir);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_RUN_DIR_READER_H_
