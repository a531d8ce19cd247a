// trace.csv: what one row prints, the way back from the file, and what a bad file says.
#include "hribench/core/trace.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "hribench/core/csv.h"
#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "test_support.h"

namespace hribench::core {
namespace {

constexpr const char* kHeader1 =
    "t_s,robot_x_m,robot_y_m,robot_heading_rad,wheel1,wheel2,wheel3,servo1_deg,servo2_deg,"
    "arm_tip_x_m,arm_tip_y_m,arm_reacting,s1_m,s2_m,s3_m,s4_m,s5_m,s6_m,clearance_m,"
    "arm_clearance_m,h1_x_m,h1_y_m,ssm_margin_m,faults\n";

TraceRow example_row() {
  TraceRow r;
  r.t_us = 1'230'000;
  r.position_m = {0.12346, -0.5};
  r.heading_rad = 0.785398163;
  r.drive = {0, 100, -100};
  r.servo1_deg = 90.0;
  r.servo2_deg = 45.26;
  r.arm_tip_m = {0.1, 0.2};
  r.arm_reacting = true;
  r.reading_m = {0.4567, std::nullopt, 4.0, std::nullopt, std::nullopt, 0.02};
  r.clearance_m = 0.3;
  r.arm_clearance_m = -0.01;
  r.people_m = {{1.0, 2.0}};
  r.ssm_margin_m = -0.25;
  return r;
}

TEST(Trace, OneRowPrintsEachValueAtItsPrecision) {
  // t to 0.01 s, positions to 0.1 mm, heading 1e-5 rad, wheels -1..1, servos 0.1 deg,
  // readings 1 mm with an empty field for no echo
  EXPECT_EQ(trace_csv({example_row()}, 1),
            std::string(kHeader1) +
                "1.23,0.1235,-0.5000,0.78540,0.00,1.00,-1.00,90.0,45.3,0.1000,0.2000,1,"
                "0.457,,4.000,,,0.020,0.3000,-0.0100,1.0000,2.0000,-0.2500,\n");
}

TEST(Trace, TheLastColumnNamesTheFaultsInForce) {
  TraceRow r = example_row();
  r.faults = "sonar[1].off+motor[2].stall";
  const std::string csv = trace_csv({r}, 1);
  EXPECT_EQ(csv.substr(csv.rfind("-0.2500,")), "-0.2500,sonar[1].off+motor[2].stall\n");
}

TEST(Trace, NoRowsIsTheHeaderAlone) {
  std::string header = kHeader1;
  header.erase(header.find(",h1_x_m,h1_y_m"), std::string(",h1_x_m,h1_y_m").size());
  // with nobody, the margin column follows the fixed ones
  EXPECT_EQ(trace_csv({}, 0), header);
  EXPECT_EQ(trace_csv({}, 1), kHeader1);
}

TEST(Trace, UnknownValuesAreEmptyFields) {
  // a recorded run without a track (bench/lab) knows no clearance and no person: NaN
  TraceRow r = example_row();
  r.clearance_m = std::nan("");
  r.arm_clearance_m = std::nan("");
  r.people_m = {{std::nan(""), std::nan("")}};
  EXPECT_EQ(trace_csv({r}, 1), std::string(kHeader1) +
                                   "1.23,0.1235,-0.5000,0.78540,0.00,1.00,-1.00,90.0,45.3,0.1000,"
                                   "0.2000,1,0.457,,4.000,,,0.020,,,,,-0.2500,\n");
}

class TraceFile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test_support::fresh_dir("trace"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& text) {
    const std::filesystem::path p = dir_ / "trace.csv";
    test_support::write(p, text);
    return p;
  }
  // what read_trace_csv says about `text`, "" when it reads it
  std::string error_of(const std::string& text) {
    try {
      read_trace_csv(write(text));
    } catch (const CsvError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(TraceFile, WrittenThenReadGivesTheRowsAsPrinted) {
  Scenario s =
      load_scenario_file((test_support::source_dir() / "scenarios" / "paper-s1.yaml").string());
  s.duration_s = 6.0;
  const RunOutput run = run_native(s, true);
  ASSERT_EQ(run.trace.size(), 601u);
  const std::string text = trace_csv(run.trace, run.num_humans);
  const std::vector<TraceRow> back = read_trace_csv(write(text));
  ASSERT_EQ(back.size(), run.trace.size());
  for (size_t i = 0; i < back.size(); ++i) {
    ASSERT_EQ(back[i], as_printed(run.trace[i])) << "row " << i;
    // within the printed precision of the value itself
    EXPECT_NEAR(back[i].position_m.x(), run.trace[i].position_m.x(), 0.5e-4);
    EXPECT_NEAR(back[i].heading_rad, run.trace[i].heading_rad, 0.5e-5);
  }
  EXPECT_EQ(trace_csv(back, run.num_humans), text);  // and the same bytes again
}

TEST_F(TraceFile, TheExampleRowReadsBack) {
  const std::vector<TraceRow> back = read_trace_csv(write(trace_csv({example_row()}, 1)));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].t_us, 1'230'000);
  EXPECT_EQ(back[0].drive[1], 100);
  EXPECT_EQ(back[0].drive[2], -100);
  EXPECT_DOUBLE_EQ(back[0].servo2_deg, 45.3);
  EXPECT_TRUE(back[0].arm_reacting);
  EXPECT_FALSE(back[0].reading_m[1].has_value());
  EXPECT_DOUBLE_EQ(*back[0].reading_m[0], 0.457);
  ASSERT_EQ(back[0].people_m.size(), 1u);
  EXPECT_DOUBLE_EQ(back[0].people_m[0].y(), 2.0);
}

TEST_F(TraceFile, EmptyClearanceAndPersonFieldsReadBackAsNaN) {
  TraceRow r = example_row();
  r.clearance_m = r.arm_clearance_m = std::nan("");
  r.people_m = {{std::nan(""), std::nan("")}};
  const std::vector<TraceRow> back = read_trace_csv(write(trace_csv({r}, 1)));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(std::isnan(back[0].clearance_m));
  EXPECT_TRUE(std::isnan(back[0].arm_clearance_m));
  EXPECT_TRUE(std::isnan(back[0].people_m[0].x()));
  EXPECT_TRUE(std::isnan(back[0].people_m[0].y()));
  // other fields stay required: an empty time is still an error
  EXPECT_THROW(
      read_trace_csv(write(std::string(kHeader1) + ",0,0,0,0,0,0,90,90,0,0,0,,,,,,,,,,\n")),
      CsvError);
}

TEST_F(TraceFile, TheFaultsColumnReadsBackAndATraceWithoutItStillReads) {
  TraceRow r = example_row();
  r.faults = "servo[1].jam";
  const std::vector<TraceRow> back = read_trace_csv(write(trace_csv({r}, 1)));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].faults, "servo[1].jam");
  ASSERT_EQ(back[0].people_m.size(), 1u);
  // a trace.csv written before the faults column existed
  std::string old = trace_csv({example_row()}, 1);
  old.erase(old.find(",faults"), std::string(",faults").size());
  old.pop_back();  // the row's empty faults field and its newline
  old.back() = '\n';
  const std::vector<TraceRow> old_back = read_trace_csv(write(old));
  ASSERT_EQ(old_back.size(), 1u);
  EXPECT_EQ(old_back[0].faults, "");
  EXPECT_DOUBLE_EQ(old_back[0].people_m[0].y(), 2.0);
}

TEST_F(TraceFile, AMissingColumnNamesItsPlaceInTheHeader) {
  std::string header = kHeader1;
  header.erase(header.find("robot_heading_rad,"), std::string("robot_heading_rad,").size());
  const std::string where = (dir_ / "trace.csv").string();
  // robot_heading_rad was the 4th name, at character 25; wheel1 now stands there
  EXPECT_EQ(error_of(header).rfind(where + ":1:25: expected column 'robot_heading_rad' here", 0),
            0u)
      << error_of(header);
}

TEST_F(TraceFile, ABadNumberNamesItsLineAndColumn) {
  std::string text = trace_csv({example_row(), example_row()}, 1);
  // line 3 is the second row; its robot_y_m "-0.5000" starts at character 13
  const size_t at = text.find("-0.5000", text.find('\n', text.find('\n') + 1));
  text.replace(at, 7, "-0.5x00");
  EXPECT_EQ(error_of(text),
            (dir_ / "trace.csv").string() + ":3:13: column 'robot_y_m': '-0.5x00' is not a number");
}

TEST_F(TraceFile, ATimeThatDoesNotRiseNamesItsLine) {
  // both rows at t = 1.23 s: the second (line 3) does not come after the first
  EXPECT_EQ(
      error_of(trace_csv({example_row(), example_row()}, 1)),
      (dir_ / "trace.csv").string() + ":3:1: t_s 1.23 does not come after the row before (1.23)");
}

/// Rows every 0.1 s from 0 to `last_s`.
std::vector<TraceRow> rows_to(double last_s) {
  std::vector<TraceRow> rows;
  for (int64_t t_us = 0; t_us <= std::llround(last_s * 1e6); t_us += 100'000) {
    TraceRow r = example_row();
    r.t_us = t_us;
    rows.push_back(r);
  }
  return rows;
}

/// what() of check_trace_reaches_end, "" when it accepts.
std::string reach_error(const std::vector<TraceRow>& rows, double duration_s) {
  try {
    check_trace_reaches_end(rows, "t.csv", duration_s);
  } catch (const CsvError& e) {
    return e.what();
  }
  return "";
}

TEST(TraceEnd, ATraceMayEndUpToOneLogPeriodBeforeTheRun) {
  EXPECT_EQ(reach_error(rows_to(5.0), 5.0), "");
  // 5.05 s is no multiple of the 0.1 s period: the last row is at 5.0 s
  EXPECT_EQ(reach_error(rows_to(5.0), 5.05), "");
  EXPECT_EQ(reach_error(rows_to(4.9), 5.0), "");  // one period before: still whole
  // two periods before: rows are missing; 49 rows (0 to 4.8 s), the last on line 50
  EXPECT_EQ(reach_error(rows_to(4.8), 5.0),
            "t.csv:50:1: the trace ends at t_s 4.80, but the run lasted 5 s (summary.json "
            "duration_s): the file is cut short; run the scenario again for a whole trace");
  // no duration to hold it to (a summary.json without one): nothing to check
  EXPECT_EQ(reach_error(rows_to(1.0), std::nan("")), "");
}

TEST(TraceColumns, NameEveryColumnWithTheDecimalsItIsPrintedWith) {
  const std::vector<TraceColumn> columns = trace_columns(2);
  ASSERT_EQ(columns.size(), 25u);  // 20 fixed, two per person, the separation margin
  EXPECT_EQ(columns[0].name, "t_s");
  EXPECT_EQ(columns[0].decimals, 2);
  EXPECT_EQ(columns[3].name, "robot_heading_rad");
  EXPECT_EQ(columns[3].decimals, 5);
  EXPECT_EQ(columns[11].name, "arm_reacting");
  EXPECT_EQ(columns[11].decimals, 0);
  EXPECT_EQ(columns[12].name, "s1_m");
  EXPECT_EQ(columns[12].decimals, 3);
  EXPECT_EQ(columns[23].name, "h2_y_m");
  EXPECT_EQ(columns[23].decimals, 4);
  EXPECT_EQ(columns[24].name, "ssm_margin_m");
  EXPECT_EQ(columns[24].decimals, 4);
  // the values trace_value gives are the row's, in the columns' units
  const TraceRow row = example_row();
  EXPECT_DOUBLE_EQ(*trace_value(row, 0), static_cast<double>(row.t_us) * 1e-6);
  EXPECT_DOUBLE_EQ(*trace_value(row, 4), row.drive[0] / 100.0);
  EXPECT_EQ(trace_value(row, 12), row.reading_m[0]);
  EXPECT_EQ(trace_value(example_row(), 22), -0.25);  // one person: ssm_margin_m is column 22
}

TEST(TraceColumns, DocsTraceMdDescribesEveryColumnAtItsPrecision) {
  // every column of the header (trace_columns and the faults text column) has a table row
  // in docs/trace.md, and a number column's row gives the step it is printed to
  const auto docs = test_support::source_dir() / "docs" / "trace.md";
  std::ifstream in(docs);
  ASSERT_TRUE(in) << "cannot open " << docs;
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with("| `")) rows.push_back(line);
  }
  const auto row_of = [&rows](const std::string& name) -> std::string {
    for (const std::string& r : rows) {
      if (r.find("`" + name + "`") != std::string::npos) return r;
    }
    return "";
  };
  const std::vector<TraceColumn> columns = trace_columns(2);
  for (const TraceColumn& c : columns) {
    const std::string row = row_of(c.name);
    EXPECT_FALSE(row.empty()) << "docs/trace.md has no row for " << c.name;
    const std::string step =
        c.decimals == 0 ? "| 1 |" : "| 0." + std::string(c.decimals - 1, '0') + "1 |";
    EXPECT_NE(row.find(step), std::string::npos)
        << "docs/trace.md: " << c.name << " is printed to " << step << ": " << row;
  }
  const std::string header = trace_csv({}, 2);
  EXPECT_TRUE(header.ends_with(",faults\n"));
  EXPECT_FALSE(row_of("faults").empty()) << "docs/trace.md has no row for faults";
}

TEST_F(TraceFile, ATraceFromBeforeTheSeparationMarginReadsWithoutIt) {
  // the same row without its last column, as hribench wrote traces before ssm_margin_m
  std::string text = trace_csv({example_row()}, 1);
  text.replace(text.find(",ssm_margin_m"), std::string(",ssm_margin_m").size(), "");
  text.replace(text.rfind(",-0.2500"), std::string(",-0.2500").size(), "");
  const std::vector<TraceRow> back = read_trace_csv(write(text));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_FALSE(back[0].ssm_margin_m.has_value());
  ASSERT_EQ(back[0].people_m.size(), 1u);
  EXPECT_DOUBLE_EQ(back[0].people_m[0].x(), 1.0);
  EXPECT_EQ(*read_trace_csv(write(trace_csv({example_row()}, 1)))[0].ssm_margin_m, -0.25);
}

TEST_F(TraceFile, AMissingFileSaysSo) {
  EXPECT_THROW(read_trace_csv(dir_ / "none.csv"), CsvError);
}

}  // namespace
}  // namespace hribench::core
