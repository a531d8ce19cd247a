// Reading a run directory back: summary.json keeps its keys' order and names the line and
// column of a syntax error; events.csv gives every row with its printed time and refuses an
// unknown actuator; a trace.csv with empty clearance and person cells (a recorded run without
// ground truth) reads them as NaN. read_run_dir reads a run directory that write_run_dir made
// back whole, and refuses a trace cut short of the run and a missing file, naming the file.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hribench/core/csv.h"
#include "hribench/core/run_dir.h"
#include "hribench/core/run_dir_reader.h"
#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/core/trace.h"
#include "test_support.h"

namespace hribench::core {
namespace {

namespace fs = std::filesystem;

class RunDirReader : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test_support::fresh_dir("run-dir-reader"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RunDirReader, SummaryKeepsFileOrderAndNamesWhereItIsBroken) {
  test_support::write(dir_ / "summary.json", "{\"zeta\": 1, \"alpha\": null}\n");
  const nlohmann::ordered_json j = read_summary_json(dir_ / "summary.json");
  EXPECT_EQ(j.begin().key(), "zeta");
  EXPECT_TRUE(j["alpha"].is_null());

  test_support::write(dir_ / "bad.json", "{\n  \"a\": 1,\n  x\n}\n");
  try {
    read_summary_json(dir_ / "bad.json");
    FAIL() << "no error";
  } catch (const RunDirError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 3);
    EXPECT_EQ(e.message().rfind("not JSON: ", 0), 0u) << e.what();
  }
  test_support::write(dir_ / "list.json", "[1, 2]\n");
  EXPECT_THROW(read_summary_json(dir_ / "list.json"), RunDirError);
  EXPECT_THROW(read_summary_json(dir_ / "none.json"), RunDirError);
}

TEST_F(RunDirReader, EventsGiveEveryRowAndRefuseAnUnknownActuator) {
  test_support::write(dir_ / "events.csv",
                      "t_s,actuator,command\n1.601922,arm,117/128\n1.785718,base,+N\n");
  const std::vector<EventRow> events = read_events_csv(dir_ / "events.csv");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].t_text, "1.601922");
  EXPECT_DOUBLE_EQ(events[0].t_s, 1.601922);
  EXPECT_EQ(events[1].actuator, "base");
  EXPECT_EQ(events[1].command, "+N");

  test_support::write(dir_ / "bad.csv", "t_s,actuator,command\n1.0,leg,up\n");
  try {
    read_events_csv(dir_ / "bad.csv");
    FAIL() << "no error";
  } catch (const CsvError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 5);
  }
}

TEST_F(RunDirReader, EmptyClearanceAndPersonCellsReadAsNaN) {
  std::string text;
  for (const TraceColumn& c : trace_columns(1)) text += (text.empty() ? "" : ",") + c.name;
  text += "\n0.00,0,0,0,0,0,0,90,90,0,0,0,,,,,,,,,,,\n";
  test_support::write(dir_ / "trace.csv", text);
  const std::vector<TraceRow> rows = read_trace_csv(dir_ / "trace.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(std::isnan(rows[0].clearance_m));
  EXPECT_TRUE(std::isnan(rows[0].arm_clearance_m));
  EXPECT_TRUE(std::isnan(rows[0].people_m[0].x()));
  // the robot's own columns stay required
  test_support::write(dir_ / "t2.csv", text.substr(0, text.find('\n') + 1) +
                                           "0.00,,0,0,0,0,0,90,90,0,0,0,,,,,,,,,,,\n");
  EXPECT_THROW(read_trace_csv(dir_ / "t2.csv"), CsvError);
}

// --- read_run_dir ---------------------------------------------------------------------------

/// DIR with the files of a traced paper-s1 run (20 s, logged every 0.01 s: 2001 rows).
RunOutput write_paper_s1(const fs::path& dir) {
  const Scenario s =
      load_scenario_file((test_support::source_dir() / "scenarios" / "paper-s1.yaml").string());
  RunOutput run = run_native(s, true);
  write_run_dir(dir, run);
  return run;
}

/// The error read_run_dir(dir) throws; fails the test when it throws none.
template <typename Error>
Error refusal(const fs::path& dir) {
  try {
    read_run_dir(dir);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << dir;
  return Error("", 0, 0, "");
}

TEST_F(RunDirReader, ReadsAWholeRunDirectoryAsItWasWritten) {
  const RunOutput run = write_paper_s1(dir_ / "r");
  const RunDirFiles files = read_run_dir(dir_ / "r");
  EXPECT_EQ(files.summary["scenario"], "paper-s1");
  EXPECT_EQ(files.summary["duration_s"], 20.0);
  ASSERT_EQ(files.trace.size(), 2001u);
  EXPECT_EQ(files.trace.back().t_us, 20'000'000);
  // the rows as the run held them, rounded as trace.csv prints them
  for (size_t i = 0; i < files.trace.size(); ++i) {
    ASSERT_EQ(files.trace[i], as_printed(run.trace[i])) << "row " << i;
  }
  ASSERT_EQ(files.events.size(), run.events.size());
  ASSERT_FALSE(files.events.empty());
  EXPECT_EQ(std::llround(files.events.front().t_s * 1e6), run.events.front().t_us);
}

TEST_F(RunDirReader, RefusesATraceCutShortOfTheRunAtItsLastRow) {
  write_paper_s1(dir_ / "cut");
  // the header and the first 1000 rows (t_s 0.00 to 9.99 of a 20 s run)
  const std::string whole = test_support::read(dir_ / "cut" / "trace.csv");
  size_t end = 0;
  for (int line = 0; line < 1001; ++line) end = whole.find('\n', end) + 1;
  test_support::write(dir_ / "cut" / "trace.csv", whole.substr(0, end));
  const CsvError e = refusal<CsvError>(dir_ / "cut");
  EXPECT_EQ(e.file(), (dir_ / "cut" / "trace.csv").string());
  EXPECT_EQ(e.line(), 1001);
  EXPECT_EQ(e.message().rfind("the trace ends at t_s 9.99, but the run lasted 20 s", 0), 0u)
      << e.what();
}

TEST_F(RunDirReader, RefusesAMissingFileNamingIt) {
  write_paper_s1(dir_ / "r");
  fs::copy(dir_ / "r", dir_ / "nosummary", fs::copy_options::recursive);
  fs::remove(dir_ / "nosummary" / "summary.json");
  const RunDirError summary = refusal<RunDirError>(dir_ / "nosummary");
  EXPECT_EQ(summary.file(), (dir_ / "nosummary" / "summary.json").string());
  EXPECT_EQ(summary.message(), "cannot be read (is this a run directory?)");

  fs::copy(dir_ / "r", dir_ / "untraced", fs::copy_options::recursive);
  fs::remove(dir_ / "untraced" / "trace.csv");
  const RunDirError trace = refusal<RunDirError>(dir_ / "untraced");
  EXPECT_EQ(trace.file(), (dir_ / "untraced" / "trace.csv").string());
  EXPECT_EQ(trace.message(), "cannot be read (is this a run directory of a traced run?)");

  fs::copy(dir_ / "r", dir_ / "noevents", fs::copy_options::recursive);
  fs::remove(dir_ / "noevents" / "events.csv");
  EXPECT_EQ(refusal<RunDirError>(dir_ / "noevents").file(),
            (dir_ / "noevents" / "events.csv").string());

  const RunDirError nowhere = refusal<RunDirError>(dir_ / "nowhere");
  EXPECT_EQ(nowhere.file(), (dir_ / "nowhere").string());
  EXPECT_EQ(nowhere.message(), "no such run directory");
  EXPECT_EQ(refusal<RunDirError>(dir_ / "r" / "summary.json").message(), "not a run directory");
}

}  // namespace
}  // namespace hribench::core
