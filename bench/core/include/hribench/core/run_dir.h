// Run directories: trace.csv, summary.json and events.csv, written whole or not at all.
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

/// Writes DIR/trace.csv (when traced), DIR/summary.json and DIR/events.csv, creating DIR.
void write_run_dir(const std::filesystem::path& dir, const RunOutput& run);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_RUN_DIR_H_
