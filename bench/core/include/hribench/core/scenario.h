// A scenario: everything a run needs besides the algorithm's code. Defaults live here and
// only here; the YAML keys are the field names (docs/scenarios.md lists them all).
#ifndef HRIBENCH_CORE_SCENARIO_H_
#define HRIBENCH_CORE_SCENARIO_H_

#include <cstdint>
#include <string>
#include <vector>

#include "hribench/controller/algorithms.h"
#include "hribench/core/faults.h"
#include "hribench/core/ssm.h"
#include "hribench/sim/world_model.h"

namespace hribench::core {

/// The `robot:` section. The controller's defaults are controller::Params's, converted to
/// SI units, so a scenario that names none runs the firmware's defaults.
struct RobotSpec {
  sim::Vec2 start{0.0, 0.0};  ///< start: [x, y], m.
  double heading_deg = 0.0;   ///< heading_deg: initial heading, deg CCW from +x.
  controller::AlgorithmId algorithm = controller::AlgorithmId::kArmFirst;  ///< algorithm.
  /// safe_distance_m: paper's 50 cm; (0, 4]. Default: Params::safe_distance_mm.
  double safe_distance_m = controller::Params{}.safe_distance_mm / 1000.0;
  /// arm_mapping. Default: Params::arm_mapping (geometric).
  controller::ArmMapping arm_mapping = controller::Params{}.arm_mapping;
  /// arm_hold_s: wait after a new arm pose, s. Default: Params::arm_hold_ms (0.2 s).
  double arm_hold_s = controller::Params{}.arm_hold_ms / 1000.0;
  /// base_hold_s: base drive before re-measure, s. Default: Params::base_hold_ms (0.5 s).
  double base_hold_s = controller::Params{}.base_hold_ms / 1000.0;

  /// Field-by-field equality.
  bool operator==(const RobotSpec&) const = default;
};

/// How the world is stepped between the board's calls (docs/performance.md). Not a
/// scenario key: a choice of the run (`--reference-step` on run and sweep).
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
  std::vector<FaultSpec> faults;       ///< faults: hardware faults and their windows (none).
  std::string source;                  ///< File the scenario came from ("" when built in code).
  StepMode step_mode = StepMode::kReference;  ///< How the run steps the world (not from YAML).

  /// Controller parameters implied by the robot section.
  controller::Params params() const;
  /// The const world the simulator runs on.
  sim::WorldModel world_model() const;

  /// Field-by-field equality.
  bool operator==(const Scenario&) const = default;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_SCENARIO_H_
