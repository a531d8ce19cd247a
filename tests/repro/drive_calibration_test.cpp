// The paper's speed experiment (section III-A): Table III repeated in simulation, and the
// speed model fitted to a table, checked against a hand computation.
#include <cmath>
#include <filesystem>
#include <numeric>

#include <gtest/gtest.h>

#include "hribench/core/csv.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/io/files.h"
#include "hribench/repro/calibration.h"
#include "hribench/repro/drive.h"
#include "test_support.h"

namespace hribench::repro {
namespace {

std::filesystem::path paper_table3() {
  return test_support::source_dir() / "data" / "paper-table3.csv";
}

TEST(DriveTable3, EveryRowWithinOnePointFiveCentimetresOfThePaper) {
  for (uint8_t i = 0; i < controller::kNumPrimitives; ++i) {
    const auto rows = reproduce_table3(sim::PlatformSpec{}, static_cast<controller::Primitive>(i));
    ASSERT_EQ(rows.size(), 12u);
    for (const auto& r : rows) {
      EXPECT_LE(std::abs(r.diff_cm), 1.5) << "test " << r.test << " primitive " << int(i);
      EXPECT_DOUBLE_EQ(r.diff_cm, r.sim_dd_cm - r.paper_dd_cm);
    }
  }
}

TEST(DriveTable3, BuiltInTableMatchesThePapersCsv) {
  const core::CsvTable t = core::read_csv_file(paper_table3().string());
  ASSERT_EQ(t.rows.size(), kPaperTable3.size());
  for (size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_EQ(t.number(i, t.require("test")), kPaperTable3[i].test);
    EXPECT_EQ(t.number(i, t.require("dt_ms")), kPaperTable3[i].dt_ms);
    EXPECT_EQ(t.number(i, t.require("dd_cm")), kPaperTable3[i].dd_cm);
  }
}

TEST(DrivePrimitive, MovesAlongTableOneHeadingAtTheLaggedTopSpeed) {
  // 2 s from rest with V = 0.2045 m/s and tau = 0.079 s:
  // V (t - tau (1 - exp(-t / tau))) = 0.2045 (2 - 0.079) = 0.39284 m
  const double expect_m = 0.2045 * (2.0 - 0.079 * (1.0 - std::exp(-2.0 / 0.079)));
  for (const auto& row : controller::kPrimitives) {
    const auto p = find_primitive(row.name);
    ASSERT_TRUE(p) << row.name;
    const DriveResult r = drive_primitive(sim::PlatformSpec{}, *p, 2.0);
    EXPECT_NEAR(r.distance_m, expect_m, 5e-4) << row.name;
    EXPECT_NEAR(r.heading_deg, row.heading_deg, 0.01) << row.name;
    EXPECT_NEAR(r.rotation_deg, 0.0, 1e-9) << row.name;
  }
  EXPECT_FALSE(find_primitive("+X"));
}

TEST(DriveTable3, CsvHasTheContractColumns) {
  const auto rows = reproduce_table3(sim::PlatformSpec{}, controller::Primitive::kMinusN);
  const core::CsvTable t = core::parse_csv(table3_csv(rows), "table3.csv");
  const std::vector<std::string> want = {"test", "dt_ms", "paper_dd_cm", "sim_dd_cm", "diff_cm"};
  EXPECT_EQ(t.header, want);
  EXPECT_EQ(t.rows.size(), 12u);
}

// The paper's Table III by hand (n = 12): the sums over the rows are
//   St  = 3 (2000 + 2500 + 3000 + 5500)                  = 39000 ms
//   Sd  = 116.5 + 151 + 178 + 332.5                      = 778 cm
//   Stt = 3 (2000^2 + 2500^2 + 3000^2 + 5500^2)          = 148500000 ms^2
//   Std = 2000 116.5 + 2500 151 + 3000 178 + 5500 332.5  = 2973250 ms cm
// slope = (n Std - St Sd) / (n Stt - St^2) = 5337000 / 261000000 = 0.0204483 cm/ms,
// intercept = (Sd - slope St) / n = -1.62356 cm, lag = -intercept / slope = 79.40 ms.
TEST(Calibration, FitOfTheTableMatchesAHandComputation) {
  const std::vector<SpeedSample> s = read_speed_table(paper_table3().string());
  ASSERT_EQ(s.size(), 12u);
  const SpeedFit f = fit_speed(s);
  const double n = 12, st = 39000, sd = 778, stt = 148500000, std_ = 2973250;
  const double slope = (n * std_ - st * sd) / (n * stt - st * st);
  const double intercept = (sd - slope * st) / n;
  EXPECT_NEAR(slope, 5337000.0 / 261000000.0, 1e-15);
  EXPECT_NEAR(f.speed_cm_per_ms, slope, 1e-12);
  EXPECT_NEAR(f.intercept_cm, intercept, 1e-9);
  EXPECT_NEAR(f.intercept_cm, -1.6235632, 1e-6);
  EXPECT_NEAR(f.lag_ms, 79.3985, 1e-3);
  // the paper's own estimate: the mean of dd / dt over the rows (it prints 0.02)
  EXPECT_NEAR(f.mean_ratio_cm_per_ms, 0.0198698, 1e-7);
  // residuals: row 1 is 38 - (2000 slope + intercept) = -1.2730 cm, the largest
  EXPECT_NEAR(f.residuals_cm[0], 38.0 - (2000.0 * slope + intercept), 1e-9);
  EXPECT_NEAR(f.max_abs_residual_cm, 1.27299, 1e-4);
  EXPECT_NEAR(f.rms_residual_cm, 0.69498, 1e-4);
}

TEST(Calibration, ExactLineIsRecoveredWithZeroResiduals) {
  // d = 0.03 (t - 100): intercept -3 cm, lag 100 ms
  const std::vector<SpeedSample> s = {{1000, 27, 2}, {2000, 57, 3}, {4000, 117, 4}};
  const SpeedFit f = fit_speed(s);
  EXPECT_NEAR(f.speed_cm_per_ms, 0.03, 1e-12);
  EXPECT_NEAR(f.intercept_cm, -3.0, 1e-9);
  EXPECT_NEAR(f.lag_ms, 100.0, 1e-7);
  EXPECT_NEAR(f.rms_residual_cm, 0.0, 1e-9);
  EXPECT_NEAR(f.mean_ratio_cm_per_ms, (0.027 + 0.0285 + 0.02925) / 3.0, 1e-12);
  EXPECT_NEAR(f.top_speed_mps(), 0.3, 1e-12);
  EXPECT_NEAR(f.spin_up_tau_s(), 0.1, 1e-9);
}

TEST(Calibration, JsonHasTheDocumentedKeys) {
  const SpeedFit f = fit_speed(read_speed_table(paper_table3().string()));
  const auto j = speed_fit_json(f);
  for (const char* key :
       {"speed_cm_per_ms", "intercept_cm", "lag_ms", "mean_ratio_cm_per_ms", "rms_residual_cm"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_DOUBLE_EQ(j["speed_cm_per_ms"].get<double>(), f.speed_cm_per_ms);
}

// The printed scenario keys parse as a scenario, and a bench run on them reproduces the
// table it was fitted to: the loop a user with their own robot goes through.
TEST(Calibration, PrintedScenarioKeysReproduceTheTable) {
  const SpeedFit f = fit_speed(read_speed_table(paper_table3().string()));
  // the paper's scenario 1 with the printed keys pasted at its end
  const std::string yaml =
      test_support::read(test_support::source_dir() / "scenarios" / "paper-s1.yaml") +
      platform_yaml(f);
  const core::Scenario s = core::parse_scenario_text(yaml, "calibrated.yaml");
  EXPECT_NEAR(s.platform.top_speed_mps, f.top_speed_mps(), 1e-4);
  EXPECT_NEAR(s.platform.spin_up_tau_s, f.lag_ms / 1000.0, 1e-4);
  for (const auto& r : reproduce_table3(s.platform, controller::Primitive::kPlusM)) {
    EXPECT_LE(std::abs(r.diff_cm), 1.5) << "test " << r.test;
  }
}

// Bad tables: one message naming file, line and column; nothing else.
struct BadTable {
  const char* name;
  const char* text;
  const char* where;  // expected "FILE:LINE:COL" suffix of the file name
  const char* says;   // part of the message
};

void PrintTo(const BadTable& t, std::ostream* os) {
  *os << t.name;
}

class CalibrationBadInput : public ::testing::TestWithParam<BadTable> {};

TEST_P(CalibrationBadInput, NamesFileLineAndColumn) {
  const BadTable& c = GetParam();
  const std::filesystem::path dir = test_support::fresh_dir(std::string("badcsv-") + c.name);
  const std::filesystem::path file = dir / "speeds.csv";
  io::write_file_atomic(file, c.text);
  try {
    read_speed_table(file.string());
    FAIL() << "no error for " << c.name;
  } catch (const core::CsvError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(file.string() + c.where, 0), 0u) << msg;
    EXPECT_NE(msg.find(c.says), std::string::npos) << msg;
  }
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Rules, CalibrationBadInput,
    ::testing::Values(
        BadTable{"NotANumber", "dt_ms,dd_cm\n2000,38\n2500, 5o.5\n", ":3:7:", "'5o.5' is not"},
        BadTable{"MissingColumn", "# speeds\ndt_ms,distance_cm\n2000,38\n",
                 ":2:1:", "no column 'dd_cm'"},
        BadTable{"TooManyFields", "dt_ms,dd_cm\n2000,38,1\n", ":2:9:", "3 field(s)"},
        BadTable{"TooFewFields", "dt_ms,dd_cm\n2000\n", ":2:5:", "1 field(s)"},
        BadTable{"EmptyField", "dt_ms,dd_cm\n2000,\n", ":2:6:", "is empty"},
        BadTable{"ZeroTime", "dt_ms,dd_cm\n0,38\n2000,40\n", ":2:1:", "dt_ms must be > 0"},
        BadTable{"Quoted", "dt_ms,dd_cm\n\"2000\",38\n", ":2:1:", "quoted"},
        BadTable{"OneRow", "dt_ms,dd_cm\n2000,38\n", ": ", "at least two rows"},
        BadTable{"OneDriveTime", "dt_ms,dd_cm\n2000,38\n2000,39\n", ": ", "two different"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hribench::repro
