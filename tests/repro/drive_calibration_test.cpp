// The paper's speed experiment (section III-A): Table III repeated in simulation, and the
// speed model fitted to a table, checked against a hand computation.
#include <cmath>
#include <filesystem>
#include <numeric>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "hribench/core/csv.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/io/files.h"
#include "hribench/repro/calibration.h"
#include "hribench/repro/drive.h"
#include "hribench/sim/world.h"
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
  const std::vector<SpeedSample> s = {
      {1000, 27, 2, std::nullopt}, {2000, 57, 3, std::nullopt}, {4000, 117, 4, std::nullopt}};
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

// --- the motor model from runs at several duties (duty_pct column) ---------------------

// A CSV of runs along +M at each duty for each drive time, made by the simulator on a
// platform with a known deadband, top speed and lag; from rest, stopped, settled.
std::string simulated_duty_table(const sim::PlatformSpec& platform) {
  std::string csv = "duty_pct,dt_ms,dd_cm\n";
  for (const int duty : {10, 20, 35, 50, 65, 80, 100}) {
    for (const int dt_ms : {1500, 3000, 4500}) {
      sim::WorldModel model;
      model.platform = platform;
      sim::WorldState s = sim::make_state(model, 1);
      s.drive = {static_cast<int8_t>(-duty), static_cast<int8_t>(duty), 0};  // +M
      sim::advance(model, s, int64_t{dt_ms} * 1000);
      s.drive = {0, 0, 0};
      sim::advance(model, s, 500'000);
      csv += fmt::format("{},{},{:.2f}\n", duty, dt_ms, s.position.norm() * 100.0);
    }
  }
  return csv;
}

TEST(CalibrationDuty, ExactModelIsRecovered) {
  // d = k (u - D) (t - t0) with k = 0.00025 cm/ms per %, D = 18 %, t0 = 80 ms, and
  // stalled runs inside the band
  std::vector<SpeedSample> s;
  int line = 2;
  for (const double u : {10.0, 15.0, 30.0, 55.0, 100.0}) {
    for (const double t : {1000.0, 2500.0, 4000.0}) {
      const double d = u <= 18.0 ? 0.0 : 0.00025 * (u - 18.0) * (t - 80.0);
      s.push_back({t, d, line++, u});
    }
  }
  const DutyFit f = fit_duty(s, "exact.csv");
  EXPECT_EQ(f.n, 9);
  EXPECT_EQ(f.stalled, 6);
  EXPECT_EQ(f.max_stalled_duty_pct, 15.0);
  EXPECT_NEAR(f.deadband_pct, 18.0, 1e-6);
  EXPECT_NEAR(f.slope_cm_per_ms_per_pct, 0.00025, 1e-12);
  EXPECT_NEAR(f.lag_ms, 80.0, 1e-6);
  EXPECT_NEAR(f.rms_residual_cm, 0.0, 1e-9);
  EXPECT_NEAR(f.top_speed_mps(), 0.00025 * 82.0 * 10.0, 1e-9);
  EXPECT_EQ(implausible_duty_fit(f), "");
}

TEST(CalibrationDuty, SimulatedRobotIsFittedBackWithinStatedTolerance) {
  // the simulator at a 25 % deadband, 0.25 m/s, 60 ms lag; distances rounded to 0.1 mm.
  // The fitted model is d = v (t - t0) per duty, the lag's exact distance
  // v (t - tau (1 - e^(-t/tau))) differs from it by v tau e^(-t/tau), under 1e-9 cm here,
  // so what is left is the rounding: deadband within 0.05 %, top speed within 0.1 %, lag
  // within 1 ms
  sim::PlatformSpec p;
  p.motor_deadband_pct = 25.0;
  p.top_speed_mps = 0.25;
  p.spin_up_tau_s = 0.060;
  const std::filesystem::path dir = test_support::fresh_dir("duty-calibration");
  const std::filesystem::path file = dir / "duty.csv";
  io::write_file_atomic(file, simulated_duty_table(p));
  const std::vector<SpeedSample> samples = read_speed_table(file.string());
  ASSERT_TRUE(samples.front().duty_pct.has_value());
  const DutyFit f = fit_duty(samples, file.string());
  EXPECT_EQ(f.stalled, 6);  // 10 % and 20 % at three drive times each
  EXPECT_NEAR(f.deadband_pct, 25.0, 0.05);
  EXPECT_NEAR(f.top_speed_mps(), 0.25, 0.25e-3);
  EXPECT_NEAR(f.lag_ms, 60.0, 1.0);
  // the printed keys give that platform back when pasted into a scenario
  const std::string yaml =
      test_support::read(test_support::source_dir() / "scenarios" / "paper-s1.yaml") +
      platform_yaml(f);
  const core::Scenario s = core::parse_scenario_text(yaml, "calibrated.yaml");
  EXPECT_NEAR(s.platform.motor_deadband_pct, 25.0, 0.1);
  EXPECT_NEAR(s.platform.top_speed_mps, 0.25, 0.3e-3);
  std::filesystem::remove_all(dir);
}

TEST(CalibrationDuty, WithoutTheColumnEveryRunIsAtFullDrive) {
  const std::vector<SpeedSample> s = read_speed_table(paper_table3().string());
  for (const SpeedSample& x : s) EXPECT_FALSE(x.duty_pct.has_value());
}

TEST(CalibrationDuty, OneDutyCannotSeparateDeadbandFromSlope) {
  const std::vector<SpeedSample> s = {
      {1000, 20, 2, 50.0}, {2000, 40, 3, 50.0}, {3000, 60, 4, 50.0}, {4000, 80, 5, 50.0}};
  try {
    fit_duty(s, "one.csv");
    FAIL() << "no error";
  } catch (const core::CsvError& e) {
    EXPECT_NE(std::string(e.what()).find("one.csv: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("two or more duty_pct"), std::string::npos) << e.what();
  }
}

TEST(CalibrationDuty, ImplausibleDeadbandIsRefused) {
  DutyFit f;
  f.n = 4;
  f.slope_cm_per_ms_per_pct = 0.002;
  f.deadband_pct = 95.0;
  f.lag_ms = 50.0;
  EXPECT_NE(implausible_duty_fit(f).find("motor_deadband_pct"), std::string::npos)
      << implausible_duty_fit(f);
  f.deadband_pct = 10.0;
  EXPECT_EQ(implausible_duty_fit(f), "");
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
        BadTable{"OneDriveTime", "dt_ms,dd_cm\n2000,38\n2000,39\n", ": ", "two different"},
        BadTable{"DutyZero", "dt_ms,dd_cm,duty_pct\n2000,38,100\n2500,0,0\n",
                 ":3:8:", "duty_pct must be in (0, 100]"},
        BadTable{"DutyAboveFull", "duty_pct,dt_ms,dd_cm\n100,2000,38\n 150,2500,50\n",
                 ":3:2:", "got 150"},
        BadTable{"DutyNotANumber", "duty_pct,dt_ms,dd_cm\nhalf,2000,38\n",
                 ":2:1:", "'half' is not"},
        BadTable{"DutyEmpty", "dt_ms,dd_cm,duty_pct\n2000,38,\n", ":2:9:", "is empty"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace hribench::repro
