// The registry of built-in algorithms: one list, used by the simulator, the command line
// and the firmware, so an algorithm added here is available everywhere.
#ifndef HRIBENCH_CONTROLLER_ALGORITHMS_H_
#define HRIBENCH_CONTROLLER_ALGORITHMS_H_

#include <stdint.h>

#include "hribench/controller/algorithm.h"
#include "hribench/controller/paper_algorithms.h"
#include "hribench/controller/potential_field.h"

namespace hribench {
namespace controller {

/// X(Class, "name", "one-line description"). Add a line to add an algorithm; its class
/// provides param_table() and param_text() (params.h).
#define HRIBENCH_ALGORITHMS(X)                                                     \
  X(ArmFirst, "arm-first", "Algorithm 1: tilt the arm away, then move the base")   \
  X(BaseFirst, "base-first", "Algorithm 2: move the base away, then tilt the arm") \
  X(PotentialField, "potential-field", "summed repulsion of all six, any drive")

/// Identifies a built-in algorithm; the order of HRIBENCH_ALGORITHMS.
enum class AlgorithmId : uint8_t {
#define HRIBENCH_ALGORITHM_ID(cls, name, doc) k##cls,
  HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_ID)
#undef HRIBENCH_ALGORITHM_ID
      kCount
};
constexpr uint8_t kNumAlgorithms = static_cast<uint8_t>(AlgorithmId::kCount);

/// Name of an algorithm as used in scenario files and on the command line.
const char* algorithm_name(AlgorithmId id);
/// One-line description of an algorithm.
const char* algorithm_description(AlgorithmId id);
/// The parameter table of an algorithm (the numbers: defaults and ranges).
ParamTable algorithm_params(AlgorithmId id);
/// Names, units and descriptions of its parameters, algorithm_params(id).count of them
/// (host use: on the Mega the texts are left out by the linker unless this is called).
const ParamText* algorithm_param_text(AlgorithmId id);
/// Every parameter of the algorithm at its default.
inline ParamValues algorithm_defaults(AlgorithmId id) {
  return default_values(algorithm_params(id));
}

/// Looks an algorithm up by name; returns false when there is none of that name.
bool find_algorithm(const char* name, AlgorithmId* id);

/// One instance of every built-in algorithm, without heap: the firmware keeps one, a
/// simulated run makes its own (the instances hold each run's state).
class AlgorithmSet {
 public:
  /// The instance for `id`.
  Algorithm& get(AlgorithmId id);

 private:
#define HRIBENCH_ALGORITHM_MEMBER(cls, name, doc) cls cls##_;
  HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_MEMBER)
#undef HRIBENCH_ALGORITHM_MEMBER
};

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_ALGORITHMS_H_
