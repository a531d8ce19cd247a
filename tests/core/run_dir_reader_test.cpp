// Reading a run directory back: summary.json keeps its keys' order and names the line and
// column of a syntax error; events.csv gives every row with its printed time and refuses an
// unknown actuator; a trace.csv with empty clearance and person cells (a recorded run without
// ground truth) reads them as NaN.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "hribench/core/csv.h"
#include "hribench/core/run_dir_reader.h"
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

}  // namespace
}  // namespace hribench::core
