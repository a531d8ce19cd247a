// Tracked positions from the lab: a CSV `t_s,body,x_m,y_m` (body = robot, person1,
// person2, ...) exported from a video tracker or a motion-capture system, in the scenario's
// world frame. Positions between samples are linear in time; before the first sample and
// after the last a body stands where that sample puts it.
#ifndef HRIBENCH_LAB_TRACK_H_
#define HRIBENCH_LAB_TRACK_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hribench/sim/geometry.h"
#include "hribench/sim/world_model.h"

namespace hribench::lab {

/// One tracked body: samples in rising time.
struct TrackedBody {
  std::vector<double> t_s;      ///< Robot time of each sample (the Start frame is 0), s.
  std::vector<sim::Vec2> at_m;  ///< Position of each sample, world frame, m.

  /// Position at robot time t_s, linear between samples, m.
  sim::Vec2 position_at(double t_s) const;
};

/// A whole track file.
struct Track {
  std::string source;                ///< File name, for messages.
  std::optional<TrackedBody> robot;  ///< The robot's centre, when tracked.
  std::vector<TrackedBody> people;   ///< person1, person2, ... in order.
};

/// Reads a track file. Alignment: a sample at file time t_s is at robot time
/// t_s - offset_s, so with offset_s = 0 the file's t = 0 is the firmware's Start frame.
/// Throws core::CsvError "FILE:LINE:COL: ..." for a missing column, a field that is not a
/// number, an unknown body, person numbers with a hole (person2 without person1), a time
/// that does not rise for its body, or a file without samples.
Track read_track_csv(const std::filesystem::path& path, double offset_s);

/// The person's path as the simulator's scripted legs (a go leg to each later sample at the
/// speed that reaches it on time, a wait leg where it stands), from robot time 0.
sim::HumanSpec human_spec(const TrackedBody& person, double radius_m);

}  // namespace hribench::lab

#endif  // HRIBENCH_LAB_TRACK_H_
