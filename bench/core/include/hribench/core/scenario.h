// A scenario: everything a run needs besides the algorithm's code. Defaults live here and
// only here; the YAML keys are the field names (docs/scenarios.md lists them all).
#ifndef HRIBENCH_CORE_SCENARIO_H_
#define HRIBENCH_CORE_SCENARIO_H_

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hribench/controller/algorithms.h"
#include "hribench/core/faults.h"
#include "hribench/core/ssm.h"
#include "hribench/sim/world_model.h"

namespace hribench::core {

/// The `robot:` section. The algorithm's parameters are its own declared ones
/// (controller/params.h): `params` holds those a file or --param set, by name, in the
/// parameter's unit; the rest keep the table's defaults, so a scenario that names none runs
/// the firmware's defaults. The old keys safe_distance_m, arm_hold_s, base_hold_s and
/// arm_mapping are other spellings of the paper algorithms' parameters (robot_params.h).
struct RobotSpec {
  sim::Vec2 start{0.0, 0.0};  ///< start: [x, y], m.
  double heading_deg = 0.0;   ///< heading_deg: initial heading, deg CCW from +x.
  controller::AlgorithmId algorithm = controller::AlgorithmId::kArmFirst;  ///< algorithm.
  /// params: NAME -> value in the unit of NAME (a choice's index), as set; none by default.
  std::map<std::string, int32_t, std::less<>> params;

  /// Equal start, heading, algorithm and resolved parameters (a value set to its default
  /// equals one left out), so a scenario written out and read back is equal.
  bool operator==(const RobotSpec& other) const;
};

/// The `metrics:` section: how a run is scored, the same for every algorithm compared.
struct MetricsSpec {
  /// safe_distance_m: a person closer than this to the base's rim is an intrusion (time
  /// unsafe, intrusion counts, the figures' safe-distance circle), m. Paper: 0.5 m. Not the
  /// algorithm's threshold, which is its own parameter (robot.params.safe_distance_mm).
  double safe_distance_m = 0.5;

  /// Field-by-field equality.
  bool operator==(const MetricsSpec&) const = default;
};

/// How the world is stepped between the board's calls (docs/performance.md). Not a
/// scenario key: a choice of the run (`--reference-step` on run and sweep; adaptive by
/// default).
enum class StepMode {
  /// Long steps while the robot rests and scripted people are clear of every metric's
  /// threshold and of each other; the fixed grid wherever an outcome can change.
  kAdaptive,
  /// Every step on the fixed WorldModel::max_step_s grid: the reference.
  kReference,
};

/// A parsed scenario. Validated: every value is in range and the start is free.
struct Scenario {
  std::string name;                    ///< name: used in output directory names.
  double duration_s = 0.0;             ///< duration_s: simulated time, s; > 0, at most 3600.
  uint64_t seed = 1;                   ///< seed: the run's random stream.
  double log_period_s = 0.01;          ///< log_period_s: trace row period, s.
  RobotSpec robot;                     ///< robot:
  std::vector<sim::HumanSpec> humans;  ///< humans: at least one.
  std::vector<sim::Box> obstacles;     ///< obstacles: optional.
  sim::SonarSpec sensors;              ///< sensors: noise, dropout, temperature, geometry.
  sim::PlatformSpec platform;          ///< platform: base, motors and arm constants.
  SsmSpec ssm;                         ///< ssm: the separation check's terms (docs/ssm.md).
  MetricsSpec metrics;                 ///< metrics: how runs are scored.
  std::vector<FaultSpec> faults;       ///< faults: hardware faults and their windows (none).
  std::string source;                  ///< File the scenario came from ("" when built in code).
  StepMode step_mode = StepMode::kAdaptive;  ///< How the run steps the world (not from YAML).
  /// people_rate_hz: how often reactive people (social-force, orca) choose a new velocity,
  /// Hz; 20 by default, between pedsim_ros's 25 Hz update rate and CrowdNav's 4 Hz
  /// (time_step 0.25 s). Between decisions they walk straight (docs/people.md).
  double people_rate_hz = 20.0;

  /// Every declared parameter of robot.algorithm: the defaults with robot.params applied.
  /// A name the algorithm does not declare, or a value out of its range (possible after
  /// --algorithm picks another algorithm), throws InputError naming this file.
  controller::ParamValues params() const;
  /// The resolved value of parameter `name` of robot.algorithm; nullopt when it has none.
  std::optional<int32_t> param(std::string_view name) const;
  /// The const world the simulator runs on.
  sim::WorldModel world_model() const;

  /// Field-by-field equality.
  bool operator==(const Scenario&) const = default;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_SCENARIO_H_
