// The paper's two reactive algorithms (section II-C): arm-first (Algorithm 1) and
// base-first (Algorithm 2).
//
// Both sweep the sensors in order. On a reading inside the safe distance they give a first
// response, re-measure the same sensor and, if it is still inside, give the second one:
// arm then base for Algorithm 1, base then arm for Algorithm 2.
//
// Where the pseudo-code and the text disagree we follow the text (docs/algorithms.md):
// the pseudo-code resets the arm at the top of every iteration, but the text and Fig. 7c
// keep the arm bent and the base moving "if these conditions persist". So the reaction
// holds until a complete sweep of all six sensors finds nobody inside the safe distance;
// then the wheels stop and the arm returns upright.
#ifndef HRIBENCH_CONTROLLER_PAPER_ALGORITHMS_H_
#define HRIBENCH_CONTROLLER_PAPER_ALGORITHMS_H_

#include <stdint.h>

#include "hribench/controller/algorithm.h"

namespace hribench {
namespace controller {

/// The paper algorithms' parameters (both share them): X(id, name, unit, default, min, max,
/// choices, description). Ranges: the HC-SR04 reads 2 cm to 4 m; a hold up to a minute.
#define HRIBENCH_PAPER_PARAMS(X)                                                            \
  X(kSafeDistanceMm, "safe_distance_mm", "mm", 500, 20, 4000, nullptr,                      \
    "a reading below it is an intrusion the algorithm answers (paper: 50 cm)")              \
  X(kArmHoldMs, "arm_hold_ms", "ms", 200, 0, 60000, nullptr,                                \
    "wait after a new arm pose before re-measuring: 45 deg at the MG995's 300 deg/s takes " \
    "150 ms, plus 50 ms to settle")                                                         \
  X(kBaseHoldMs, "base_hold_ms", "ms", 500, 0, 60000, nullptr,                              \
    "how long a base move drives before re-measuring: the motors reach 99.8% of top speed " \
    "after 6 tau = 0.47 s")                                                                 \
  X(kArmMapping, "arm_mapping", "", 0, 0, 1, "geometric|paper",                             \
    "the arm pose for the sensor that read the intrusion: geometric (tilt straight away) "  \
    "or paper (Table II verbatim)")
HRIBENCH_DECLARE_PARAMS(PaperParam, kPaperParams, HRIBENCH_PAPER_PARAMS)

/// The paper parameters as typed fields, read from values of kPaperParams.
struct PaperParams {
  uint16_t safe_distance_mm = 500;                  ///< Intrusion threshold, mm.
  uint16_t arm_hold_ms = 200;                       ///< Wait after a new arm pose, ms.
  uint16_t base_hold_ms = 500;                      ///< Base drive before the re-measure, ms.
  ArmMapping arm_mapping = ArmMapping::kGeometric;  ///< Sensor-to-arm-pose mapping.

  /// From resolved values (valid_values(kPaperParams, v) holds).
  static PaperParams from(const ParamValues& v) {
    PaperParams p;
    p.safe_distance_mm =
        static_cast<uint16_t>(v.value[static_cast<uint8_t>(PaperParam::kSafeDistanceMm)]);
    p.arm_hold_ms = static_cast<uint16_t>(v.value[static_cast<uint8_t>(PaperParam::kArmHoldMs)]);
    p.base_hold_ms = static_cast<uint16_t>(v.value[static_cast<uint8_t>(PaperParam::kBaseHoldMs)]);
    p.arm_mapping = static_cast<ArmMapping>(v.value[static_cast<uint8_t>(PaperParam::kArmMapping)]);
    return p;
  }
};

/// Shared mechanics of the two paper algorithms; `arm_first` picks the order.
class PaperReactive : public Algorithm {
 public:
  void begin(Board& board, const ParamValues& params) override;
  void loop(Board& board) override;

  /// The declared parameters (kPaperParams).
  static ParamTable param_table() { return kPaperParams; }
  /// Their names, units and descriptions.
  static const ParamText* param_text() { return kPaperParamsText; }

 protected:
  explicit PaperReactive(bool arm_first) : arm_first_(arm_first) {}
  ~PaperReactive() = default;

 private:
  enum class Response : uint8_t { kArm, kBase };

  /// Pings `sensor` and reports whether it reads inside the safe distance.
  bool unsafe(Board& board, uint8_t sensor);
  /// Tilts the arm away from `sensor`, waiting for the servos when the pose changes.
  void move_arm(Board& board, uint8_t sensor);
  /// Drives the base away from `sensor` for the base hold; the wheels keep running after.
  void move_base(Board& board, uint8_t sensor);
  void respond(Board& board, Response response, uint8_t sensor);
  /// Stops the wheels and sets the arm upright, if they are not already.
  void relax(Board& board);

  bool arm_first_;
  PaperParams params_;
  ArmPose arm_ = kArmUpright;
  int8_t drive_[kNumWheels] = {0, 0, 0};
};

/// Algorithm 1: the arm answers first, the base if the intrusion persists.
class ArmFirst final : public PaperReactive {
 public:
  ArmFirst() : PaperReactive(true) {}
};

/// Algorithm 2: the base answers first, the arm if the intrusion persists.
class BaseFirst final : public PaperReactive {
 public:
  BaseFirst() : PaperReactive(false) {}
};

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_PAPER_ALGORITHMS_H_
