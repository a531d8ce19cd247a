// results.csv of a sweep: one row per run, `run_id, point_id, algorithm, seed`, one column
// per varied path, then every metric of summary.json that is not also a varied path (a
// varied duration_s is one column, holding the varied value: column names are unique). A
// row is typed (the run's Summary) and becomes text only when written; a row read back (resume,
// merge) must format to the very bytes it was read from, so a merged or resumed file is
// byte-for-byte the file an uninterrupted sweep writes.
#ifndef HRIBENCH_SWEEP_RESULTS_H_
#define HRIBENCH_SWEEP_RESULTS_H_

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hribench/controller/algorithms.h"
#include "hribench/core/input_error.h"
#include "hribench/core/metrics.h"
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

/// One row of results.csv: the run's key, its varied values and its metrics.
struct ResultRow {
  size_t run_id = 0;    ///< The run, 0 .. sweep.num_runs()-1.
  size_t point_id = 0;  ///< Its grid point.
  controller::AlgorithmId algorithm = controller::AlgorithmId::kArmFirst;
  uint64_t seed = 0;  ///< The replicate's seed.
  /// One cell per vary entry, as results.csv writes it. These are inputs (YAML values
  /// and drawn numbers of the expansion), kept as the text that names them.
  std::vector<std::string> varied;
  core::Summary summary;         ///< The run's metrics.
  double safe_distance_m = 0.0;  ///< The scenario's safe distance, m (a metric column).
};

/// The metric columns of results.csv, in summary.json order: every metric (scenario,
/// algorithm, seed, version and runner are left out: the first three have their own
/// columns, the version is in sweep.expanded.yaml, and a sweep always runs natively).
const std::vector<std::string>& result_metric_names();

/// Metric `metric` (an index into result_metric_names()) of `row` as a number; counts
/// become doubles, a null (an optional metric without a value) is nullopt, a per-person
/// metric (avg_speed_mps) gives the mean over the people (nullopt with nobody).
std::optional<double> result_metric_value(const ResultRow& row, size_t metric);

/// The row of run `run_id`, which ran the scenario of `replicate` and produced `run`. A
/// metric that is also a varied path takes the varied value (duration_s: the run's, before
/// its rounding to the microsecond), as the row read back from results.csv does.
ResultRow make_result_row(const Sweep& sweep, size_t run_id, const Replicate& replicate,
                          const core::RunOutput& run);

/// The results.csv line of `row` (with its newline). Counts are integers, reals are in
/// shortest round-trip form (the numbers of summary.json), a null is an empty cell.
/// A metric that is also a varied path of `sweep` (varying duration_s) is written once, in
/// its varied column: every column name of results.csv is unique.
std::string result_csv_line(const Sweep& sweep, const ResultRow& row);

/// A results.csv line read back: the row, or why the line is not one of the sweep.
struct ParsedResultLine {
  std::optional<ResultRow> row;  ///< Set when the line is a row of the sweep.
  std::string error;             ///< When row is unset: what is wrong, for a message.
};

/// Parses one line of a results.csv of `sweep` (without its newline), the inverse of
/// result_csv_line: the run's key must agree with the sweep's run layout, and the line
/// must be exactly what result_csv_line writes for the row it holds. read_results_file
/// reads files with it; it is public for the round-trip test.
ParsedResultLine parse_result_line(std::string_view line, const Sweep& sweep);

/// results.csv text: the header, then `rows` in run_id order (the input is not changed);
/// with no rows, the header line alone.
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
/// layout), be written as result_csv_line writes it (parse_result_line) and appear once. Only the
/// last line may be torn (no newline at the end); any other bad line throws ResultsError naming it.
/// With `allow_torn_tail` false a torn last line throws too. A missing file throws.
ResultsFile read_results_file(const std::filesystem::path& path, const Sweep& sweep,
                              bool allow_torn_tail);

/// read_results_file of `text`, the contents of a file that errors name `file`.
ResultsFile parse_results_text(std::string_view text, const std::string& file, const Sweep& sweep,
                               bool allow_torn_tail);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_RESULTS_H_
