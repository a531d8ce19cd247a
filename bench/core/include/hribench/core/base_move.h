// What counts as a base move (summary.json's base_moves, docs/metrics.md): the same for
// every algorithm, whether it drives the wheels at full speed or varies their speed.
#ifndef HRIBENCH_CORE_BASE_MOVE_H_
#define HRIBENCH_CORE_BASE_MOVE_H_

#include <cstdint>

#include "hribench/controller/platform.h"

namespace hribench::core {

/// A new move needs the commanded direction of travel to turn more than this from the
/// direction the current move began with, rad (45 deg: half the 60 deg between
/// neighbouring Table I primitives, so every change of primitive counts and a speed
/// change or a slow drift of a continuous command does not).
inline constexpr double kBaseMoveTurn_rad = 45.0 * 3.14159265358979323846 / 180.0;

/// Counts base moves from the sequence of wheel commands. A base move begins when the
/// commanded drive leaves rest (a start), or when, while driving, the direction of
/// translation the wheels command (sum of drive_i d_i over the wheel directions, DESIGN.md
/// section 3) has turned more than kBaseMoveTurn_rad from the direction the current move
/// began with. A speed change along the same direction, a stop, and a command that only
/// spins the base (no translation) while moving are not moves.
class BaseMoveCounter {
 public:
  /// Takes the next wheel command (drives in -100..100); true when it begins a move.
  bool on_command(const int8_t drive[controller::kNumWheels]);

 private:
  bool moving_ = false;   ///< The last command drove a wheel.
  bool has_dir_ = false;  ///< The current move has a direction of translation.
  double dir_x_ = 0.0;    ///< That direction, a unit vector in the robot frame.
  double dir_y_ = 0.0;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_BASE_MOVE_H_
