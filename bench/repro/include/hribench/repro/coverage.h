// Sensor coverage: where around the robot a person is seen by at least one HC-SR04, over
// bearing and rim-to-body clearance, computed with the simulator's own sonar (sim::ping).
#ifndef HRIBENCH_REPRO_COVERAGE_H_
#define HRIBENCH_REPRO_COVERAGE_H_

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "hribench/plot/gnuplot.h"
#include "hribench/sim/world.h"

namespace hribench::repro {

/// A run of bearings at which nobody is seen, degrees CCW from the robot's +x axis.
struct BearingGap {
  double from_deg = 0.0;   ///< Start, in [0, 360).
  double width_deg = 0.0;  ///< Extent CCW from `from_deg`.
};

/// Coverage on the circle of bearings at one clearance.
struct CoverageRing {
  double clearance_m = 0.0;       ///< Rim-to-body clearance of the person.
  double covered_fraction = 0.0;  ///< Fraction of bearings at which >= 1 sensor sees them.
  double largest_gap_deg = 0.0;   ///< Widest run of unseen bearings (0: none).
  std::vector<BearingGap> gaps;   ///< All unseen runs, CCW from bearing 0.
};

/// Asks the simulator's sonar which sensors would report a standing person. The robot
/// stands at the origin with heading 0; noise and dropout are off (geometry only).
class SensorCoverage {
 public:
  /// A person of `person_radius_m` (> 0) around a robot with these constants.
  SensorCoverage(const sim::PlatformSpec& platform, const sim::SonarSpec& sonar,
                 double person_radius_m);

  /// Bit k set when sensor k (0-based) reports the person centred at `bearing_deg` with
  /// rim-to-body clearance `clearance_m` (centre at base radius + clearance + radius).
  unsigned seen_by(double bearing_deg, double clearance_m);

  /// Number of sensors that report the person there.
  int count(double bearing_deg, double clearance_m);

  /// Coverage of the circle at `clearance_m`: sampled every `step_deg`, with every
  /// seen/unseen boundary then refined by bisection to 1e-6 deg.
  CoverageRing ring(double clearance_m, double step_deg = 0.25);

  /// The world the sonar is asked about: the robot at the origin, one person.
  const sim::WorldModel& model() const { return model_; }
  /// The person's radius, m.
  double person_radius_m() const { return radius_m_; }

 private:
  double boundary_deg(double seen_deg, double unseen_deg, double clearance_m);

  sim::WorldModel model_;
  sim::WorldState state_;
  double radius_m_;
};

/// The coverage command's JSON: radius_m, clearance_m, covered_fraction, largest_gap_deg,
/// gaps [{from_deg, to_deg, width_deg}], full_coverage_below_m (largest clearance on the
/// figure's grid up to which every bearing is seen) and the sensor geometry used.
nlohmann::ordered_json coverage_json(SensorCoverage& coverage, const CoverageRing& ring);

/// Largest clearance, on a 1 mm grid from 0 up to `max_clearance_m`, at and below which
/// every bearing is seen; 0 when there is a gap even at contact.
double full_coverage_below_m(SensorCoverage& coverage, double max_clearance_m = 1.0);

/// Writes STEM-grid.dat (bearing, clearance, x, y, sensors seeing) and STEM-ring.csv
/// (covered fraction against clearance), and draws STEM: a polar heat map of how many
/// sensors see the person, with the circle at `ring.clearance_m` marked, beside the
/// covered fraction against clearance.
plot::FigureFiles draw_coverage_figure(const std::filesystem::path& stem, SensorCoverage& coverage,
                                       const CoverageRing& ring, double max_clearance_m = 1.5);

}  // namespace hribench::repro

#endif  // HRIBENCH_REPRO_COVERAGE_H_
