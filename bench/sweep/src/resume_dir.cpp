#include "hribench/sweep/resume_dir.h"

#include <fmt/format.h>

#include "hribench/io/files.h"
#include "hribench/sweep/results.h"

namespace hribench::sweep {

bool open_resume_dir(const ResumeDir& dir,
                     const std::function<RowsFileState(const std::filesystem::path&)>& read_rows) {
  const std::filesystem::path spec = dir.folder / dir.spec_name, rows = dir.folder / dir.rows_name;
  bool fresh = true, torn_row_dropped = false;
  if (std::filesystem::exists(spec)) {
    if (io::read_file(spec) != dir.spec_text) {
      throw ResultsError(spec.string(), 0,
                         fmt::format("this directory holds {}; choose another --out, or delete "
                                     "the directory to start over",
                                     dir.other));
    }
    if (std::filesystem::exists(rows)) {
      const RowsFileState found = read_rows(rows);
      // without even a whole header the file is started again
      if (found.good_bytes > 0) {
        fresh = false;
        if (found.torn_tail) {
          std::filesystem::resize_file(rows, found.good_bytes);
          torn_row_dropped = true;
        }
      }
    }
  } else if (std::filesystem::exists(rows)) {
    throw ResultsError(rows.string(), 0,
                       fmt::format("a {} without {} beside it: not a {} directory this command "
                                   "wrote; choose another --out",
                                   dir.rows_name, dir.spec_name, dir.kind));
  }
  std::filesystem::create_directories(dir.folder);
  if (!std::filesystem::exists(spec)) {
    io::write_file_atomic(spec, dir.spec_text, io::Durability::kSynced);
  }
  if (fresh) io::write_file_atomic(rows, dir.header, io::Durability::kSynced);
  return torn_row_dropped;
}

}  // namespace hribench::sweep
