#include <cmath>

#include "hribench/sim/world_model.h"

namespace hribench::sim {

double PlatformSpec::max_tilt_rad() const {
  return std::asin(std::min(1.0, footprint_radius_m / arm_length_m));
}

}  // namespace hribench::sim
