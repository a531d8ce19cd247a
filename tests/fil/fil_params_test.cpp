// Declared parameters reach the firmware: a non-default value set in YAML travels in the
// Config frame (protocol 2) and changes what the Mega does exactly as it changes the native
// run.
#include <cstdint>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "hribench/core/runner.h"
#include "hribench/core/scenario_yaml.h"
#include "hribench/fil/fil_runner.h"
#include "hribench/io/files.h"

namespace hribench::fil {
namespace {

/// paper-s1 with its `safe_distance_m: 0.5` line replaced by `robot_line`.
core::Scenario paper_s1_with(const std::string& robot_line) {
  const std::string path = HRIBENCH_SCENARIO_DIR "/paper-s1.yaml";
  std::string text = *io::read_file(path);
  const std::string from = "safe_distance_m: 0.5";
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  text.replace(at, from.size(), robot_line);
  return core::parse_scenario_text(text, path);
}

/// When the arm first moves, s; nullopt when it never does.
std::optional<double> first_arm_s(const core::RunOutput& r) {
  for (const auto& e : r.events) {
    if (e.kind == core::ActuatorEvent::Kind::kArm) return e.t_us * 1e-6;
  }
  return std::nullopt;
}

TEST(FilParams, ASafeDistanceFromYamlMovesTheArmsReactionAlikeNativelyAndOnTheMega) {
  const core::Scenario near = paper_s1_with("safe_distance_m: 0.5");
  const core::Scenario far = paper_s1_with("params: {safe_distance_mm: 800}");
  ASSERT_EQ(far.param("safe_distance_mm"), 800);
  EXPECT_EQ(far.metrics.safe_distance_m, 0.5);  // scored as before

  const FilOutput fil_near = run_fil(near, HRIBENCH_FIRMWARE_ELF, {.trace = false});
  const FilOutput fil_far = run_fil(far, HRIBENCH_FIRMWARE_ELF, {.trace = false});
  // the firmware took the value from the Config frame and says so in its ConfigAck
  ASSERT_TRUE(fil_far.stats.config_acked);
  EXPECT_TRUE(fil_far.stats.config_from_host);
  EXPECT_EQ(fil_far.stats.config.params.value[0], 800);
  EXPECT_EQ(fil_near.stats.config.params.value[0], 500);

  const core::RunOutput native_far = core::run_native(far, false);
  const auto n = first_arm_s(native_far), f = first_arm_s(fil_far.run),
             f_near = first_arm_s(fil_near.run);
  ASSERT_TRUE(n && f && f_near);
  // the person walks in at 0.25 m/s: 0.3 m more threshold answers about 1.2 s sooner
  EXPECT_LT(*f, *f_near - 0.8);
  // and the native run agrees with the firmware: same events, the first one within a frame
  ASSERT_EQ(native_far.events.size(), fil_far.run.events.size());
  EXPECT_NEAR(*n, *f, 0.021);
  EXPECT_NEAR(native_far.summary.min_clearance_m, fil_far.run.summary.min_clearance_m, 0.02);
}

}  // namespace
}  // namespace hribench::fil
