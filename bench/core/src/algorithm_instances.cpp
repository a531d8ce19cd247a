#include "hribench/core/algorithm_instances.h"

#include "hribench/controller/algorithm_set.h"

namespace hribench::core {

AlgorithmInstances::AlgorithmInstances() : set_(std::make_unique<controller::AlgorithmSet>()) {}

AlgorithmInstances::~AlgorithmInstances() = default;

controller::Algorithm& AlgorithmInstances::get(controller::AlgorithmId id) {
  return set_->get(id);
}

}  // namespace hribench::core
