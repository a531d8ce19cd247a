// The report of a sweep: report.md, stats.csv, paired.csv and figures. sweep_stats.h has
// the numbers behind it, report_markdown.h its sections.
#ifndef HRIBENCH_SWEEP_REPORT_H_
#define HRIBENCH_SWEEP_REPORT_H_

#include <filesystem>
#include <vector>

#include "hribench/sweep/expansion.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/expansion.h"
#include "hribench/sweep/spec.h"

namespace hribench::sweep {

/// Writes DIR/report.md, DIR/stats.csv, DIR/paired.csv and DIR/figures/ (gnuplot scripts,
/// their data, PNG and SVG) for `rows` (any order; a shard's rows give a report marked
/// partial). The text files depend only on the sweep and the rows.
void write_sweep_report(const std::filesystem::path& dir, const Sweep& sweep,
                        const std::vector<ResultRow>& rows, const Shard& shard);

}  // namespace hribench::sweep

#endif  // HRIBENCH_SWEEP_REPORT_H_
