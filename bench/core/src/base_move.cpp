#include "hribench/core/base_move.h"

#include <cmath>

#include "hribench/sim/kinematics.h"

namespace hribench::core {

bool BaseMoveCounter::on_command(const int8_t drive[controller::kNumWheels]) {
  const bool driving = drive[0] != 0 || drive[1] != 0 || drive[2] != 0;
  if (!driving) {
    moving_ = false;
    has_dir_ = false;
    return false;
  }
  // the commanded translation's direction (its length and the 2/3 factor do not matter)
  const Eigen::Vector2d v = sim::wheel_directions() * Eigen::Vector3d(drive[0], drive[1], drive[2]);
  const double len = v.norm();
  const bool translates = len > 1e-9;
  const bool start = !moving_;
  moving_ = true;
  if (!translates) return start;  // a spin: a start from rest, else no new direction
  const double x = v.x() / len, y = v.y() / len;
  const bool turned = has_dir_ && x * dir_x_ + y * dir_y_ < std::cos(kBaseMoveTurn_rad);
  if (start || turned || !has_dir_) {
    dir_x_ = x;
    dir_y_ = y;
    has_dir_ = true;
  }
  return start || turned;
}

}  // namespace hribench::core
