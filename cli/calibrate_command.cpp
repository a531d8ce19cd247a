// hribench calibrate FILE.csv [--json] [--out DIR]: fit the base speed model to a measured
// table of drive time against distance (the paper's Table III, or your own robot's); with a
// duty_pct column, the motor model's deadband and slope from runs at several drives.
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "command_support.h"
#include "commands.h"
#include "hribench/io/files.h"
#include "hribench/plot/figure_report.h"
#include "hribench/repro/calibration.h"

namespace hribench::cli {
namespace {

struct CalibrateArgs {
  std::string file;
  bool json = false;
  std::string out;
};

// With a duty_pct column: the motor model (deadband, slope, lag) from runs at several drives.
void calibrate_duty(const CalibrateArgs& args, const std::vector<repro::SpeedSample>& samples) {
  const repro::DutyFit fit = repro::fit_duty(samples, args.file);
  if (const std::string why = repro::implausible_duty_fit(fit); !why.empty()) {
    throw CommandError(kBadInput, fmt::format("{}: {}", args.file, why));
  }
  const std::filesystem::path dir = args.out.empty() ? "out/calibrate" : args.out;
  std::filesystem::create_directories(dir);
  nlohmann::ordered_json j = repro::duty_fit_json(fit);
  io::write_file_atomic(dir / "calibration.json", j.dump(2) + "\n");
  io::write_file_atomic(dir / "platform.yaml", repro::platform_yaml(fit));
  const plot::FigureFiles fig = repro::draw_duty_figure(dir / "calibration", samples, fit);
  if (args.json) {
    fmt::print("{}\n", j.dump(2));
    fmt::print(stderr, "hribench: wrote {}, {} and {}\n", (dir / "calibration.json").string(),
               (dir / "platform.yaml").string(),
               fig.drawn ? fig.png.string() : fig.script.string());
    if (!fig.drawn) fmt::print(stderr, "hribench: {}\n", fig.problem);
    return;
  }
  fmt::print("{}: {} runs that moved, {} stalled{}\n", args.file, fit.n, fit.stalled,
             fit.stalled > 0 ? fmt::format(" (duty up to {:g} %)", fit.max_stalled_duty_pct) : "");
  fmt::print("  least squares     dd = k (duty - D) (dt - t0)  (R^2 {:.5f})\n", fit.r_squared);
  fmt::print("  deadband D        {:.2f} %\n", fit.deadband_pct);
  fmt::print("  slope k           {:.7f} cm/ms per %  ({:.5f} cm/ms at full drive)\n",
             fit.slope_cm_per_ms_per_pct, fit.full_speed_cm_per_ms());
  fmt::print("  lag t0            {:.1f} ms\n", fit.lag_ms);
  fmt::print("  residuals         rms {:.3f} cm, largest {:.3f} cm\n", fit.rms_residual_cm,
             fit.max_abs_residual_cm);
  if (fit.stalled > 0 && fit.max_stalled_duty_pct > fit.deadband_pct) {
    fmt::print("  note: a run at {:g} % stalled, above the fitted deadband\n",
               fit.max_stalled_duty_pct);
  }
  fmt::print("\nScenario keys that run the bench on this fit (paste into a scenario):\n{}\n",
             repro::platform_yaml(fit));
  fmt::print("Wrote:\n  {}\n  {}\n", (dir / "calibration.json").string(),
             (dir / "platform.yaml").string());
  plot::print_figure_files(fig, ", calibration-data.csv");
}

void calibrate(const CalibrateArgs& args) {
  // read and fit before anything is written
  const std::vector<repro::SpeedSample> samples = repro::read_speed_table(args.file);
  if (samples.front().duty_pct) {
    calibrate_duty(args, samples);
    return;
  }
  const repro::SpeedFit fit = repro::fit_speed(samples);
  // a fit run would refuse is refused here, before anything is written
  if (const std::string why = repro::implausible_fit(fit); !why.empty()) {
    throw CommandError(kBadInput, fmt::format("{}: {}", args.file, why));
  }
  const std::filesystem::path dir = args.out.empty() ? "out/calibrate" : args.out;
  std::filesystem::create_directories(dir);
  nlohmann::ordered_json j = repro::speed_fit_json(fit);
  io::write_file_atomic(dir / "calibration.json", j.dump(2) + "\n");
  io::write_file_atomic(dir / "platform.yaml", repro::platform_yaml(fit));
  const plot::FigureFiles fig = repro::draw_calibration_figure(dir / "calibration", samples, fit);

  if (args.json) {
    // stdout holds exactly the JSON object; where the files went is said on stderr
    fmt::print("{}\n", j.dump(2));
    fmt::print(stderr, "hribench: wrote {}, {} and {}\n", (dir / "calibration.json").string(),
               (dir / "platform.yaml").string(),
               fig.drawn ? fig.png.string() : fig.script.string());
    if (!fig.drawn) fmt::print(stderr, "hribench: {}\n", fig.problem);
    return;
  }
  fmt::print("{}: {} runs\n", args.file, fit.n);
  fmt::print("  least squares     dd = {:.5f} cm/ms x dt {:+.3f} cm  (R^2 {:.5f})\n",
             fit.speed_cm_per_ms, fit.intercept_cm, fit.r_squared);
  fmt::print("  lag               {:.1f} ms  (-intercept / slope: d = v (t - t0))\n", fit.lag_ms);
  fmt::print("  mean of ratios    {:.5f} cm/ms  (the paper's estimate, sum(dd/dt) / n)\n",
             fit.mean_ratio_cm_per_ms);
  fmt::print("  residuals         rms {:.3f} cm, largest {:.3f} cm\n", fit.rms_residual_cm,
             fit.max_abs_residual_cm);
  fmt::print("  {:>5} {:>8} {:>8} {:>9} {:>9}\n", "line", "dt_ms", "dd_cm", "fit_cm", "resid_cm");
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    fmt::print("  {:>5} {:>8g} {:>8g} {:>9.2f} {:>+9.2f}\n", s.line, s.dt_ms, s.dd_cm,
               fit.speed_cm_per_ms * s.dt_ms + fit.intercept_cm, fit.residuals_cm[i]);
  }
  fmt::print("\nScenario keys that run the bench on this fit (paste into a scenario):\n{}\n",
             repro::platform_yaml(fit));
  fmt::print("Wrote:\n  {}\n  {}\n", (dir / "calibration.json").string(),
             (dir / "platform.yaml").string());
  plot::print_figure_files(fig, ", calibration-data.csv");
}

void add_calibrate_command(CLI::App& app) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Fit the base speed model d = v (t - t0) to a CSV of drive times and distances "
      "(columns dt_ms, dd_cm), or with a duty_pct column the motor model "
      "d = k (duty - D) (t - t0) with its deadband D, and print the scenario keys that apply it");
  cmd->add_option("file", args->file,
                  "CSV with columns dt_ms and dd_cm, optionally duty_pct (others ignored)")
      ->required();
  cmd->add_flag("--json", args->json, "Print the fit as one JSON object on stdout");
  cmd->add_option("--out", args->out,
                  "Folder for calibration.json, platform.yaml and the figure (default: "
                  "out/calibrate)");
  cmd->callback([args] { calibrate(*args); });
}

const CommandRegistration kRegistration{32, add_calibrate_command};

}  // namespace
}  // namespace hribench::cli
