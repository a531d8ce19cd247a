// Run directories: trace.csv, events.csv, missed_pings.csv and summary.json, each written
// whole or not at all.
#ifndef HRIBENCH_CORE_RUN_DIR_H_
#define HRIBENCH_CORE_RUN_DIR_H_

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "hribench/core/world_driver.h"
#include "hribench/io/files.h"  // write_file_atomic, which the writers here rest on

namespace hribench::core {

/// summary.json of a run: the contract's keys first, in the contract's order.
nlohmann::ordered_json summary_json(const RunOutput& run);

/// events.csv: one row per actuator command change (t_s, actuator, command).
std::string events_csv(const RunOutput& run);

/// missed_pings.csv: one row per missed ping (t_s; sensor 1-6; person_m, the nearest person
/// in the cone; reported_m, what the module reported, empty for no echo).
std::string missed_pings_csv(const RunOutput& run);

/// Writes DIR/trace.csv (when traced), DIR/events.csv, DIR/missed_pings.csv and
/// DIR/summary.json, creating DIR's parents. The files are written into a staging folder
/// beside DIR that then replaces DIR whole (io::StagedDir), so DIR never holds files of two
/// runs, not even after a SIGKILL; any other file an earlier run left in DIR (figures, a
/// replay page) goes with it. Throws std::runtime_error naming the file and the OS error
/// when a write fails (nothing of the new run is left then), or when DIR is a file, or a
/// folder that holds files but no run (no events.csv), which it will not replace.
void write_run_dir(const std::filesystem::path& dir, const RunOutput& run);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_RUN_DIR_H_
