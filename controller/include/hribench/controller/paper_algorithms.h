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

/// Shared mechanics of the two paper algorithms; `arm_first` picks the order.
class PaperReactive : public Algorithm {
 public:
  void begin(Board& board, const Params& params) override;
  void loop(Board& board) override;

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
  Params params_;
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
