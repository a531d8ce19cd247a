// A fresh instance of every algorithm for one native run, made in a .cpp of its own so that
// only that file (algorithm_instances.cpp) names the algorithms' classes: editing an
// algorithm rebuilds it, not the runner.
#ifndef HRIBENCH_CORE_ALGORITHM_INSTANCES_H_
#define HRIBENCH_CORE_ALGORITHM_INSTANCES_H_

#include <memory>

#include "hribench/controller/algorithm.h"
#include "hribench/controller/algorithms.h"

namespace hribench::core {

/// One controller::AlgorithmSet on the heap: what the firmware holds in its globals, made
/// anew for every run and at every simulated reset.
class AlgorithmInstances {
 public:
  AlgorithmInstances();
  ~AlgorithmInstances();
  AlgorithmInstances(const AlgorithmInstances&) = delete;
  AlgorithmInstances& operator=(const AlgorithmInstances&) = delete;

  /// The instance of algorithm `id`.
  controller::Algorithm& get(controller::AlgorithmId id);

 private:
  std::unique_ptr<controller::AlgorithmSet> set_;
};

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_ALGORITHM_INSTANCES_H_
