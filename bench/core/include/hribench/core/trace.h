// trace.csv: one row per log period of simulated time (the output contract, README).
#ifndef HRIBENCH_CORE_TRACE_H_
#define HRIBENCH_CORE_TRACE_H_

#include <array>
#include <optional>
#include <string>

#include "hribench/controller/platform.h"
#include "hribench/sim/world.h"

namespace hribench::core {

/// Builds trace.csv in memory; rows are appended by the run's driver.
class TraceWriter {
 public:
  /// Writes the header for `num_humans` people.
  explicit TraceWriter(size_t num_humans);

  /// Appends the row for the current state. `readings` are the sensors' latest ranges.
  void row(const sim::WorldModel& model, const sim::WorldState& state,
           const std::array<std::optional<double>, controller::kNumSensors>& readings,
           double clearance_m, double arm_clearance_m);

  /// The whole CSV text so far.
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_TRACE_H_
