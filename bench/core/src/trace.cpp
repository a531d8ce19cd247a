#include "hribench/core/trace.h"

#include <iterator>

#include <fmt/format.h>

namespace hribench::core {

TraceWriter::TraceWriter(size_t num_humans) {
  text_ =
      "t_s,robot_x_m,robot_y_m,robot_heading_rad,wheel1,wheel2,wheel3,servo1_deg,servo2_deg,"
      "arm_tip_x_m,arm_tip_y_m,arm_reacting,s1_m,s2_m,s3_m,s4_m,s5_m,s6_m,clearance_m,"
      "arm_clearance_m";
  for (size_t k = 1; k <= num_humans; ++k)
    fmt::format_to(std::back_inserter(text_), ",h{0}_x_m,h{0}_y_m", k);
  text_ += '\n';
}

void TraceWriter::row(const sim::WorldModel& model, const sim::WorldState& state,
                      const std::array<std::optional<double>, controller::kNumSensors>& readings,
                      double clearance_m, double arm_clearance_m) {
  auto out = std::back_inserter(text_);
  const sim::Vec2 tip = sim::arm_tip(model, state);
  const bool reacting = state.servo1_cmd_deg != controller::kServoUprightDeg ||
                        state.servo2_cmd_deg != controller::kServoUprightDeg;
  fmt::format_to(
      out, "{:.2f},{:.4f},{:.4f},{:.5f},{:.2f},{:.2f},{:.2f},{:.1f},{:.1f},{:.4f},{:.4f},{:d}",
      static_cast<double>(state.t_us) * 1e-6, state.position.x(), state.position.y(),
      state.heading_rad, state.drive[0] / 100.0, state.drive[1] / 100.0, state.drive[2] / 100.0,
      state.servo1_deg, state.servo2_deg, tip.x(), tip.y(), reacting ? 1 : 0);
  for (const auto& r : readings) {
    if (r) {
      fmt::format_to(out, ",{:.3f}", *r);
    } else {
      text_ += ',';
    }
  }
  fmt::format_to(out, ",{:.4f},{:.4f}", clearance_m, arm_clearance_m);
  for (const sim::Vec2& h : state.humans) fmt::format_to(out, ",{:.4f},{:.4f}", h.x(), h.y());
  text_ += '\n';
}

}  // namespace hribench::core
