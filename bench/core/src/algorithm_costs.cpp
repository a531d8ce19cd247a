#include "hribench/core/algorithm_costs.h"

#include <string_view>

namespace hribench::core {

AlgorithmCosts algorithm_costs(controller::AlgorithmId id, const controller::ParamValues& params) {
  // keyed by name: the registry's ids past the paper's two are places, not names
  const std::string_view name = controller::algorithm_name(id);
  AlgorithmCosts c;
  if (name == "ssm") {
    // its 32-bit S_p (three multiplications, four divisions), the speed's division and the
    // flee direction; the clock reads for T_r at the pass's start and end
    c.pass_start_us = 25;
    c.decide_wheels_us = 270;
    c.decide_arm_us = 270;
    c.decide_state_us = 236;
    c.pass_end_us = 21;
  } else if (name == "potential-field") {
    // the field's velocity (four divisions) and the inverse kinematics (seven), then the
    // arm's direction against the sum (six dot products)
    c.decide_wheels_us = 610;
    c.decide_arm_us = 670;
    c.decide_state_us = 670;
    c.then_us = 65;
    const controller::ParamTable table = controller::algorithm_params(id);
    const int8_t influence =
        controller::find_param(controller::algorithm_param_text(id), table.count, "influence_mm");
    if (influence >= 0 && influence < params.count) {
      c.decide_within_mm = static_cast<uint32_t>(params.value[influence]);
    }
  }
  return c;
}

}  // namespace hribench::core
