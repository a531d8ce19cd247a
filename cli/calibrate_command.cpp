// hribench calibrate FILE.csv [--json] [--out DIR]: fit the base speed model to a measured
// table of drive time against distance (the paper's Table III, or your own robot's); with a
// duty_pct column, the motor model's deadband and slope from runs at several drives.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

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

// What a calibration mode (the speed model, or the motor model from a duty_pct column)
// decides: the fit's verdict, files and report lines. write_and_report does the rest alike.
struct Calibration {
  std::string implausible;      ///< Why the fit is no robot's (implausible_fit), or "".
  nlohmann::ordered_json json;  ///< calibration.json, and stdout under --json.
  std::string platform_yaml;    ///< platform.yaml, and the scenario keys printed.
  /// Writes STEM-data.csv and draws the figure at STEM.
  std::function<plot::FigureFiles(const std::filesystem::path& stem)> draw_figure;
  /// The text report's lines about the fit, before the scenario keys.
  std::function<void()> print_fit;
};

// The base speed model d = v (t - t0), fitted by least squares.
Calibration calibrate_speed(const CalibrateArgs& args,
                            const std::vector<repro::SpeedSample>& samples) {
  const repro::SpeedFit fit = repro::fit_speed(samples);
  return {repro::implausible_fit(fit), repro::speed_fit_json(fit), repro::platform_yaml(fit),
          [&samples, fit](const std::filesystem::path& stem) {
            return repro::draw_calibration_figure(stem, samples, fit);
          },
          [&args, &samples, fit] {
            fmt::print("{}: {} runs\n", args.file, fit.n);
            fmt::print("  least squares     dd = {:.5f} cm/ms x dt {:+.3f} cm  (R^2 {:.5f})\n",
                       fit.speed_cm_per_ms, fit.intercept_cm, fit.r_squared);
            fmt::print("  lag               {:.1f} ms  (-intercept / slope: d = v (t - t0))\n",
                       fit.lag_ms);
            fmt::print("  mean of ratios    {:.5f} cm/ms  (the paper's estimate, sum(dd/dt) / n)\n",
                       fit.mean_ratio_cm_per_ms);
            fmt::print("  residuals         rms {:.3f} cm, largest {:.3f} cm\n",
                       fit.rms_residual_cm, fit.max_abs_residual_cm);
            fmt::print("  {:>5} {:>8} {:>8} {:>9} {:>9}\n", "line", "dt_ms", "dd_cm", "fit_cm",
                       "resid_cm");
            for (size_t i = 0; i < samples.size(); ++i) {
              const auto& s = samples[i];
              fmt::print("  {:>5} {:>8g} {:>8g} {:>9.2f} {:>+9.2f}\n", s.line, s.dt_ms, s.dd_cm,
                         fit.speed_cm_per_ms * s.dt_ms + fit.intercept_cm, fit.residuals_cm[i]);
            }
          }};
}

// With a duty_pct column: the motor model (deadband, slope, lag) from runs at several drives.
Calibration calibrate_duty(const CalibrateArgs& args,
                           const std::vector<repro::SpeedSample>& samples) {
  const repro::DutyFit fit = repro::fit_duty(samples, args.file);
  return {repro::implausible_duty_fit(fit), repro::duty_fit_json(fit), repro::platform_yaml(fit),
          [&samples, fit](const std::filesystem::path& stem) {
            return repro::draw_duty_figure(stem, samples, fit);
          },
          [&args, fit] {
            fmt::print("{}: {} runs that moved, {} stalled{}\n", args.file, fit.n, fit.stalled,
                       fit.stalled > 0
                           ? fmt::format(" (duty up to {:g} %)", fit.max_stalled_duty_pct)
                           : "");
            fmt::print("  least squares     dd = k (duty - D) (dt - t0)  (R^2 {:.5f})\n",
                       fit.r_squared);
            fmt::print("  deadband D        {:.2f} %\n", fit.deadband_pct);
            fmt::print("  slope k           {:.7f} cm/ms per %  ({:.5f} cm/ms at full drive)\n",
                       fit.slope_cm_per_ms_per_pct, fit.full_speed_cm_per_ms());
            fmt::print("  lag t0            {:.1f} ms\n", fit.lag_ms);
            fmt::print("  residuals         rms {:.3f} cm, largest {:.3f} cm\n",
                       fit.rms_residual_cm, fit.max_abs_residual_cm);
            if (fit.stalled > 0 && fit.max_stalled_duty_pct > fit.deadband_pct) {
              fmt::print("  note: a run at {:g} % stalled, above the fitted deadband\n",
                         fit.max_stalled_duty_pct);
            }
          }};
}

// Refuses a fit run would refuse, else writes calibration.json, platform.yaml and the
// figure into --out and reports them (the JSON on stdout under --json, else the text).
void write_and_report(const CalibrateArgs& args, const Calibration& c) {
  if (!c.implausible.empty()) {
    throw CommandError(kBadInput, fmt::format("{}: {}", args.file, c.implausible));
  }
  const std::filesystem::path dir = args.out.empty() ? "out/calibrate" : args.out;
  std::filesystem::create_directories(dir);
  io::write_file_atomic(dir / "calibration.json", c.json.dump(2) + "\n");
  io::write_file_atomic(dir / "platform.yaml", c.platform_yaml);
  const plot::FigureFiles fig = c.draw_figure(dir / "calibration");

  if (args.json) {
    // stdout holds exactly the JSON object; where the files went is said on stderr
    fmt::print("{}\n", c.json.dump(2));
    fmt::print(stderr, "hribench: wrote {}, {} and {}\n", (dir / "calibration.json").string(),
               (dir / "platform.yaml").string(),
               fig.drawn ? fig.png.string() : fig.script.string());
    if (!fig.drawn) fmt::print(stderr, "hribench: {}\n", fig.problem);
    return;
  }
  c.print_fit();
  fmt::print("\nScenario keys that run the bench on this fit (paste into a scenario):\n{}\n",
             c.platform_yaml);
  fmt::print("Wrote:\n  {}\n  {}\n", (dir / "calibration.json").string(),
             (dir / "platform.yaml").string());
  plot::print_figure_files(fig, ", calibration-data.csv");
}

void calibrate(const CalibrateArgs& args) {
  // read and fit before anything is written; a fit run would refuse is refused then too
  const std::vector<repro::SpeedSample> samples = repro::read_speed_table(args.file);
  write_and_report(args, samples.front().duty_pct ? calibrate_duty(args, samples)
                                                  : calibrate_speed(args, samples));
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
