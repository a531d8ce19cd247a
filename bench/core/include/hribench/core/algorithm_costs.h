// What an algorithm's own arithmetic costs the Mega in a loop pass, between its Board calls
// (controller/algorithm_costs.h): the part of the firmware's time that core::FirmwareCosts
// (the calls themselves) leaves out. Each algorithm declares its own beside its class
// (controller::Algorithm::mega_costs); measured per algorithm on the firmware ELF in
// firmware-in-the-loop (tests/fil/fil_costs_test.cpp, docs/timing.md "What an algorithm's
// arithmetic costs"). The native board charges them where the firmware spends them.
#ifndef HRIBENCH_CORE_ALGORITHM_COSTS_H_
#define HRIBENCH_CORE_ALGORITHM_COSTS_H_

#include "hribench/controller/algorithm_costs.h"
#include "hribench/controller/algorithms.h"

namespace hribench::core {

/// One algorithm's arithmetic per loop pass, us at 16 MHz (controller::AlgorithmCosts).
using AlgorithmCosts = controller::AlgorithmCosts;

/// The costs algorithm `id` declares for a run with `params` (all 0 for one that declares
/// none, such as an algorithm from outside the tree not yet measured): the registry's
/// controller::algorithm_costs.
using controller::algorithm_costs;

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_ALGORITHM_COSTS_H_
