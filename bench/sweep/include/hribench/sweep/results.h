// results.csv of a sweep: one row per run, `run_id, point_id, algorithm, seed`, one column
// per varied path, then every metric of summary.json. Rows are kept as text cells, exactly
// as written, so that a merged or resumed file is byte-for-byte the file an uninterrupted
// sweep writes.
#ifndef HRIBENCH_SWEEP_RESULTS_H_
#define HRIBENCH_SWEEP_RESULTS_H_

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hribench/core/input_error.h"
#include "hribench/core/world_driver.h"
#include "hribench/sweep/expansion.h"

namespace hribench::sweep {

/// A results file that is not what the sweep writes: an InputError "FILE:LINE: MESSAGE"
/// (":LINE" left out when the whole file is at fault).
class ResultsError : public core::InputError {
 public:
  ResultsError(const std::string& file, int line, const std::string& message)
      : core::InputError(file, line, 0, message) {}
};

/// Number of leading columns before the varied paths: run_id, point_id, algorithm, seed.
constexpr size_t kResultsKeyColumns = 4;

/// The summary.json keys that become results.csv columns, in summary.json order: every
/// metric (scenario, algorithm, seed and version are left out: the first three have their
/// own columns, the version is in sweep.expanded.yaml).
const std::vector<std::string>& result_metric_names();

/// The column names of a sweep's results.csv.
std::vector<std::string> results_header(const Sweep& sweep);

/// One row of results.csv.
struct ResultRow {
  size_t run_id = 0;               ///< The run, 0 .. sweep.num_runs()-1.
  std::vector<std::string> cells;  ///< Every column, as written (unquoted).
};

/// The row of run `run_id`, which ran the scenario of `replicate` and produced `run`.
ResultRow make_result_row(const Sweep& sweep, size_t run_id, const Replicate& replicate,
                          const core::RunOutput& run);

/// One CSV line (with its newline): cells holding a comma, a quote or a newline are quoted.
std::string csv_line(const std::vector<std::string>& cells);

/// results.csv text: the header, then `rows` in run_id order (the input is not changed).
std::string results_csv_text(const Sweep& sweep, std::vector<ResultRow> rows);

/// What reading a results file found.
struct ResultsFile {
  std::vector<ResultRow> rows;  ///< The complete rows, in file order.
  /// Bytes of the file that hold the header and the complete rows. A file that ends in a
  /// row cut short (a crash in the middle of a write) is longer than this, and the rest
  /// is the torn row that a resume drops.
  size_t good_bytes = 0;
  bool torn_tail = false;  ///< Whether the file ended in a torn row.
};

/// Reads `path` as a results.csv of `sweep`: the header must be the sweep's and every row
/// must belong to the sweep (its run_id, point_id, algorithm and seed agree with the run
/// layout) and appear once. Only the last line may be torn (no newline at the end); any
/// other bad line throws ResultsError naming it. With `allow_torn_tail` false a torn last
/// line throws too. A missing file throws.
ResultsFile read_results_file(const std::filesystem::path& path, const Sweep& sweep,
                              bool allow_torn_tail);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_RESULTS_H_
