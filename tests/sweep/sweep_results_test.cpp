// results.csv rows: typed rows written as summary.json's numbers, and read back to the
// very same bytes (what resume and merge rely on).
#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "hribench/core/run_dir.h"
#include "hribench/sweep/results.h"
#include "hribench/sweep/runner.h"
#include "hribench/sweep/spec.h"
#include "test_support.h"

namespace hribench::sweep {
namespace {

namespace fs = std::filesystem;

/// A sweep without varied paths, so a row's cells hold no commas.
Sweep plain_sweep() {
  return parse_sweep(YAML::Load("name: plain\n"
                                "algorithms: [arm-first, base-first]\n"
                                "runs_per_point: 2\n"
                                "scenario:\n"
                                "  name: plain\n"
                                "  duration_s: 1\n"
                                "  robot: {start: [0, 0], algorithm: arm-first}\n"
                                "  humans: [{start: [2, 0]}]\n"),
                     "plain.yaml", ".");
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

/// A run whose every metric has its own value; a null first contact.
core::RunOutput distinct_run() {
  core::RunOutput run;
  run.safe_distance_m = 0.45;
  core::Summary& s = run.summary;
  s.duration_s = 60.0;
  s.min_clearance_m = 0.1;  // not exact in binary: needs the shortest round-trip form
  s.min_arm_clearance_m = 1.0 / 3.0;
  s.contacts = 2;
  s.contact_time_s = 1e-7;
  s.time_unsafe_s = 123456789.125;
  s.time_unsafe_at_rest_s = 0.5;
  s.intrusions = 3;
  s.reaction_latency_s = 0.0625;
  s.max_reaction_latency_s = 0.2;
  s.unanswered_intrusions = 1;
  s.arm_reactions = 4;
  s.base_moves = 5;
  s.base_travel_m = 2.75;
  s.pings = 1200;
  s.missed_pings = 6;
  s.obstacle_contacts = 7;
  s.loops = 800;
  s.mean_loop_s = 0.075;
  s.robot_on_person_contacts = 1;
  s.person_on_robot_contacts = 2;
  s.intimate_space_time_pct = 12.5;
  s.personal_space_time_pct = 100.0 / 3.0;
  s.social_space_time_pct = 40.0;
  s.danger_frequency = 0.05;
  s.min_time_to_collision_s = 0.35;
  s.path_length_m = 3.5;
  s.time_not_moving_s = 20.25;
  s.avg_speed_mps = {0.25, 1.0 / 3.0};
  s.min_ssm_margin_m = -0.125;
  s.ssm_violation_time_s = 4.5;
  s.ssm_reaction_time_s = 0.229;
  return run;
}

TEST(ResultRow, MetricColumnsAreTheMetricsOfSummaryJsonWithItsNumbers) {
  const Sweep s = plain_sweep();
  const auto reps = expand_sweep(s);
  const core::RunOutput run = distinct_run();
  const std::string line = result_csv_line(s, make_result_row(s, 3, reps[1], run));
  ASSERT_EQ(line.back(), '\n');
  const std::vector<std::string> cells = split_commas(line.substr(0, line.size() - 1));
  // run 3 is replicate 1 under base-first
  ASSERT_GE(cells.size(), 4u);
  EXPECT_EQ(cells[0], "3");
  EXPECT_EQ(cells[1], "0");
  EXPECT_EQ(cells[2], "base-first");
  EXPECT_EQ(cells[3], fmt::format("{}", replicate_seed(s.study.seed, 1)));
  // then every metric key of summary.json, in its order, as its JSON number
  std::vector<std::string> keys, expected;
  const nlohmann::ordered_json summary = core::summary_json(run);
  for (const auto& [key, value] : summary.items()) {
    // the run's identity and its faults list (the scenario's, not a measurement)
    if (key == "scenario" || key == "algorithm" || key == "seed" || key == "version" ||
        key == "runner" || key == "faults" || key == "params")
      continue;
    keys.push_back(key);
    if (value.is_null()) {
      expected.push_back("");
    } else if (value.is_array()) {
      // one value per person, separated by ';'
      std::string cell;
      for (const auto& v : value)
        cell += (cell.empty() ? "" : ";") + fmt::format("{}", v.get<double>());
      expected.push_back(cell);
    } else if (value.is_number_float()) {
      expected.push_back(fmt::format("{}", value.get<double>()));
    } else {
      expected.push_back(value.dump());
    }
  }
  EXPECT_EQ(result_metric_names(), keys);
  EXPECT_EQ(std::vector<std::string>(cells.begin() + 4, cells.end()), expected);
  // spot checks a person can read
  EXPECT_EQ(cells[4 + 1], "0.1");                 // min_clearance_m
  EXPECT_EQ(cells[4 + 2], "0.3333333333333333");  // min_arm_clearance_m
  EXPECT_EQ(cells[4 + 3], "2");                   // contacts
  EXPECT_EQ(cells[4 + 5], "");                    // first_contact_s: null
  // avg_speed_mps: one value per person
  const auto& names = result_metric_names();
  const size_t m =
      static_cast<size_t>(std::find(names.begin(), names.end(), "avg_speed_mps") - names.begin());
  ASSERT_LT(m, names.size());
  EXPECT_EQ(cells[cells.size() - names.size() + m], "0.25;0.3333333333333333");
}

TEST(ResultRow, PerPersonCellsReadBackAndAverageForTheStatistics) {
  const Sweep s = plain_sweep();
  const auto reps = expand_sweep(s);
  core::RunOutput run = distinct_run();
  const ResultRow row = make_result_row(s, 3, reps[1], run);
  const std::string line = result_csv_line(s, row);
  const ParsedResultLine back = parse_result_line(line.substr(0, line.size() - 1), s);
  ASSERT_TRUE(back.row) << back.error;
  EXPECT_EQ(back.row->summary.avg_speed_mps, run.summary.avg_speed_mps);
  const auto& names = result_metric_names();
  const size_t m =
      static_cast<size_t>(std::find(names.begin(), names.end(), "avg_speed_mps") - names.begin());
  ASSERT_LT(m, names.size());
  // the mean of 0.25 and 1/3
  EXPECT_DOUBLE_EQ(*result_metric_value(*back.row, m), (0.25 + 1.0 / 3.0) / 2.0);
  // a cell with a stray separator is not one hribench writes
  const std::string good = line.substr(0, line.size() - 1);
  const size_t at = good.find("0.25;");
  ASSERT_NE(at, std::string::npos);
  std::string bad = good.substr(0, at);
  bad.append("0.25;;").append(good, at + 5);
  EXPECT_FALSE(parse_result_line(bad, s).row);
}

TEST(ResultRow, RowsOfARealSweepReadBackToTheSameBytesAndValues) {
  // grid, uniform and disc (a quoted "[x, y]" cell) entries, both algorithms
  const Sweep s =
      load_sweep_file((test_support::source_dir() / "sweeps/approach-speed.yaml").string());
  const auto reps = expand_sweep(s);
  const std::vector<size_t> ids = {0, 1, 41, 60, 158, 159};
  const std::vector<ResultRow> rows = run_sweep_rows(s, reps, ids, 1);
  ASSERT_EQ(rows.size(), ids.size());
  bool saw_null = false, saw_quote = false;
  for (const ResultRow& row : rows) {
    const std::string line = result_csv_line(s, row);
    saw_quote = saw_quote || line.find('"') != std::string::npos;
    const ParsedResultLine back = parse_result_line(line.substr(0, line.size() - 1), s);
    ASSERT_TRUE(back.row) << back.error << "\n" << line;
    EXPECT_EQ(result_csv_line(s, *back.row), line);
    EXPECT_EQ(back.row->run_id, row.run_id);
    EXPECT_EQ(back.row->point_id, row.point_id);
    EXPECT_EQ(back.row->algorithm, row.algorithm);
    EXPECT_EQ(back.row->seed, row.seed);
    EXPECT_EQ(back.row->varied, row.varied);
    for (size_t m = 0; m < result_metric_names().size(); ++m) {
      // bit for bit: the shortest round-trip form loses nothing
      EXPECT_EQ(result_metric_value(*back.row, m), result_metric_value(row, m))
          << result_metric_names()[m];
      saw_null = saw_null || !result_metric_value(row, m);
    }
  }
  EXPECT_TRUE(saw_quote);
  EXPECT_TRUE(saw_null);
}

TEST(ResultRow, AVariedPathThatIsAlsoAMetricIsOneColumn) {
  // walker-speed varies duration_s, also a metric: one duration_s column, the varied one
  const Sweep s =
      load_sweep_file((test_support::source_dir() / "sweeps/walker-speed.yaml").string());
  const auto reps = expand_sweep(s);
  const std::string text = results_csv_text(s, {});
  const std::vector<std::string> header = split_commas(text.substr(0, text.size() - 1));
  EXPECT_EQ(std::set<std::string>(header.begin(), header.end()).size(), header.size()) << text;
  EXPECT_EQ(std::count(header.begin(), header.end(), "duration_s"), 1) << text;
  EXPECT_EQ(header[4], "duration_s");  // the first varied path, after the four key columns
  EXPECT_EQ(header.size(), 4 + s.vary.size() + result_metric_names().size() - 1);

  // a row holds the varied value once, reads back to its bytes, and keeps it as the metric
  const std::vector<ResultRow> rows = run_sweep_rows(s, reps, {0, 7}, 1);
  for (const ResultRow& row : rows) {
    const std::string line = result_csv_line(s, row);
    EXPECT_EQ(split_commas(line.substr(0, line.size() - 1)).size(), header.size()) << line;
    EXPECT_EQ(row.summary.duration_s, 30.0);
    const ParsedResultLine back = parse_result_line(line.substr(0, line.size() - 1), s);
    ASSERT_TRUE(back.row) << back.error << "\n" << line;
    EXPECT_EQ(result_csv_line(s, *back.row), line);
    EXPECT_EQ(back.row->summary.duration_s, 30.0);
  }
  // and a file of them reads back whole
  const fs::path dir = test_support::fresh_dir("varied-metric");
  test_support::write(dir / "results.csv", results_csv_text(s, rows));
  EXPECT_EQ(read_results_file(dir / "results.csv", s, false).rows.size(), 2u);
  fs::remove_all(dir);
}

TEST(ResultRow, ALineThatIsNotWrittenAsHribenchWritesItIsRefused) {
  const Sweep s = plain_sweep();
  const auto reps = expand_sweep(s);
  const std::string good = result_csv_line(s, make_result_row(s, 0, reps[0], distinct_run()));
  std::vector<std::string> cells = split_commas(good.substr(0, good.size() - 1));
  const auto with = [&](size_t column, const std::string& text) {
    std::vector<std::string> c = cells;
    c[column] = text;
    std::string line;
    for (size_t i = 0; i < c.size(); ++i) line += (i ? "," : "") + c[i];
    return parse_result_line(line, s);
  };
  EXPECT_TRUE(with(4 + 1, "0.1").row);
  // the same number written otherwise would not survive a resume byte for byte
  EXPECT_EQ(with(4 + 1, "0.10").error,
            "column min_clearance_m holds '0.10', not a number as hribench writes it");
  EXPECT_EQ(with(4 + 3, "2.0").error,
            "column contacts holds '2.0', not an integer as hribench writes it");
  EXPECT_EQ(with(4 + 1, "").error,
            "column min_clearance_m holds '', not a number as hribench writes it");
  EXPECT_EQ(with(4 + 5, "x").error,
            "column first_contact_s holds 'x', not a number or nothing as hribench writes it");
  EXPECT_EQ(with(0, "9").error, "run_id '9' is not a run of this sweep (0..3)");
  EXPECT_EQ(with(2, "base-first").error,
            fmt::format("run 0 should have point_id 0, algorithm arm-first and seed {}",
                        replicate_seed(s.study.seed, 0)));
  EXPECT_EQ(parse_result_line("0,0", s).error,
            "expected 38 fields, found 2");  // 4 key columns, 34 metrics
  EXPECT_EQ(parse_result_line("\"0\"" + good.substr(1, good.size() - 2), s).error,
            "the row is not quoted as hribench writes it");
}

}  // namespace
TEST(ResultsFile, AFileFromBeforeTheSocialAndSeparationMetricsIsRefusedByName) {
  // the header hribench wrote before these columns: key columns and the 21 metrics up to
  // mean_loop_s
  const Sweep s = plain_sweep();
  std::string old = "run_id,point_id,algorithm,seed";
  for (const auto& m : result_metric_names()) {
    old += ',';
    old += m;
    if (m == "mean_loop_s") break;
  }
  const auto dir = test_support::fresh_dir("old-results");
  test_support::write(dir / "results.csv", old + "\n");
  try {
    read_results_file(dir / "results.csv", s, true);
    FAIL() << "an old results.csv was read";
  } catch (const ResultsError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("results.csv:1: the metric columns are those of another hribench "
                        "version; the file lacks robot_on_person_contacts, "),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("ssm_reaction_time_s. Rerun the sweep into a new directory"),
              std::string::npos)
        << what;
  }
  // another sweep's header keeps the general message
  test_support::write(dir / "results.csv", "run_id,point_id,algorithm,seed,x\n");
  try {
    read_results_file(dir / "results.csv", s, true);
    FAIL() << "another sweep's results.csv was read";
  } catch (const ResultsError& e) {
    EXPECT_NE(std::string(e.what()).find("not that of this sweep"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace hribench::sweep
