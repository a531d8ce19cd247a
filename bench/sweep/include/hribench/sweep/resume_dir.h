// An output directory a study resumes in: `hribench sweep` (sweep.expanded.yaml beside
// results.csv) and `hribench search` (search.expanded.yaml beside runs.csv) keep a copy of
// the expanded spec and an append-only rows file, and a second run of the same command
// continues where a killed one stopped. open_resume_dir is the check both do first.
#ifndef HRIBENCH_SWEEP_RESUME_DIR_H_
#define HRIBENCH_SWEEP_RESUME_DIR_H_

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace hribench::sweep {

/// The files of one resumable output directory, and what this command would write in them.
struct ResumeDir {
  std::filesystem::path folder;  ///< The output directory (--out).
  std::string spec_name;         ///< The expanded spec's copy in it: "sweep.expanded.yaml".
  std::string spec_text;         ///< The copy this command writes (and an old one must equal).
  std::string rows_name;         ///< The append-only rows file in it: "results.csv".
  std::string header;            ///< The rows file's header, written when it starts afresh.
  /// What a different spec copy means, for the message: "another sweep, shard or hribench
  /// version".
  std::string other;
  std::string kind;  ///< The command's study, for the message: "sweep" or "search".
};

/// What a rows file already read holds of itself.
struct RowsFileState {
  size_t good_bytes = 0;   ///< Bytes up to the end of the last whole row (0: not a whole header).
  bool torn_tail = false;  ///< Whether a torn last row follows them.
};

/// Prepares `dir.folder` for a run that keeps the rows a killed one left: a spec copy that
/// differs from spec_text is refused ("this directory holds OTHER; ..."), as is a rows file
/// without a spec copy ("not a KIND directory this command wrote"), both as ResultsError. An
/// existing rows file is read by `read_rows` (which keeps what it needs of the rows, and may
/// throw); a torn last row is cut off the file, and a file without a whole header is started
/// again. Then the folder, the spec copy and (when starting afresh) the header are written,
/// synced. Returns whether a torn row was cut off.
bool open_resume_dir(const ResumeDir& dir,
                     const std::function<RowsFileState(const std::filesystem::path&)>& read_rows);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_RESUME_DIR_H_
