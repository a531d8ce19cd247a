// One instance of every algorithm, without heap. It names every algorithm's class, so it
// includes the generated list and with it every algorithm's header: include it only where
// instances are made (the firmware's main.cpp, the native runner's algorithm_instances.cpp,
// tests of algorithms), never from a header.
#ifndef HRIBENCH_CONTROLLER_ALGORITHM_SET_H_
#define HRIBENCH_CONTROLLER_ALGORITHM_SET_H_

#include "hribench/controller/algorithm.h"
#include "hribench/controller/algorithm_list.h"  // generated (cmake/algorithm_registry.cmake)
#include "hribench/controller/algorithms.h"

namespace hribench {
namespace controller {

/// One instance of every algorithm of the build: the firmware keeps one, a simulated run
/// makes its own (the instances hold each run's state).
class AlgorithmSet {
 public:
  /// The instance for `id` (id < kNumAlgorithms; the first one otherwise).
  Algorithm& get(AlgorithmId id);

 private:
#define HRIBENCH_ALGORITHM_MEMBER(index, cls, name, doc) cls a##index##_;
  HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_MEMBER)
#undef HRIBENCH_ALGORITHM_MEMBER
};

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_ALGORITHM_SET_H_
