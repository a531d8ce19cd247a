// HC-SR04 geometry: the nearest point of a target inside a sensor's cone.
#ifndef HRIBENCH_SIM_SONAR_H_
#define HRIBENCH_SIM_SONAR_H_

#include <optional>

#include "hribench/sim/geometry.h"
#include "hribench/sim/world_model.h"

namespace hribench::sim {

/// Where a sensor is and where it looks, in the world frame.
struct Beam {
  Vec2 origin;            ///< Sensor position, m.
  double heading_rad;     ///< Beam axis.
  double half_angle_rad;  ///< Half the cone's full angle.
};

/// A beam's directions as unit vectors (unit() of its axis and of its edges, heading_rad
/// minus and plus half_angle_rad) and the cosine of its half angle: what range_to_disc
/// needs besides the origin, worked out once for every disc a ping looks at.
struct BeamDirections {
  Vec2 axis{1.0, 0.0};
  Vec2 low_edge{1.0, 0.0};   ///< unit(heading_rad - half_angle_rad).
  Vec2 high_edge{1.0, 0.0};  ///< unit(heading_rad + half_angle_rad).
  double cos_half = 1.0;     ///< cos(half_angle_rad).
};

/// The directions of `beam`.
BeamDirections beam_directions(const Beam& beam);

/// Distance from the beam origin to the nearest point of a disc (centre c, radius r)
/// that lies inside the cone; nullopt when no part of the disc is inside. 0 when the
/// origin is inside the disc.
std::optional<double> range_to_disc(const Beam& beam, const Vec2& c, double r);

/// The same with the beam's directions given (beam_directions(beam)); the same result to
/// the bit.
std::optional<double> range_to_disc(const Beam& beam, const BeamDirections& dirs, const Vec2& c,
                                    double r);

/// The same for an axis-aligned box.
std::optional<double> range_to_box(const Beam& beam, const Box& box);

/// The same with the beam's directions given (beam_directions(beam)); the same result to
/// the bit, without the edges' trigonometry.
std::optional<double> range_to_box(const Beam& beam, const BeamDirections& dirs, const Box& box);

/// Speed of sound, m/s, at `temperature_c`: 331.3 sqrt(1 + T / 273.15).
double speed_of_sound_mps(double temperature_c);

}  // namespace hribench::sim

#endif  // HRIBENCH_SIM_SONAR_H_
