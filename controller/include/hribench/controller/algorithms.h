// The registry of algorithms: ids, names and parameter tables, looked up at run time. The
// list itself is not here: it is generated from controller/algorithms.cmake (the
// built-ins) and the directories of HRIBENCH_USER_ALGORITHMS into the build directory
// (cmake/algorithm_registry.cmake), and only controller/src/algorithms.cpp and
// algorithm_set.h include it. So this header, which most of the bench includes, does not
// change when an algorithm is added or edited, and neither do the files that include it.
#ifndef HRIBENCH_CONTROLLER_ALGORITHMS_H_
#define HRIBENCH_CONTROLLER_ALGORITHMS_H_

#include <stdint.h>

#include "hribench/controller/algorithm_costs.h"
#include "hribench/controller/params.h"

namespace hribench {
namespace controller {

/// Identifies an algorithm: its place in the registry, 0..kNumAlgorithms-1. The paper's two
/// are always the first two (the build checks it) and have names here; any other id is a
/// number, found by name with find_algorithm().
enum class AlgorithmId : uint8_t {
  kArmFirst = 0,   ///< Algorithm 1 ("arm-first").
  kBaseFirst = 1,  ///< Algorithm 2 ("base-first").
};

/// How many algorithms this build holds (built-ins and HRIBENCH_USER_ALGORITHMS). Defined
/// with the list in algorithms.cpp, hence not a constant expression.
extern const uint8_t kNumAlgorithms;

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

/// What algorithm `id`'s own arithmetic costs the Mega per pass when run with `params`:
/// its class's mega_costs() (algorithm.h; all 0 for one that declares none). Host use:
/// the native board charges it; on the Mega the linker leaves it out.
AlgorithmCosts algorithm_costs(AlgorithmId id, const ParamValues& params);

/// Whether algorithm `id` commands continuous drives rather than threshold commands: its
/// class's continuous_drive() (algorithm.h; false for one that declares none). Host use:
/// the referee's tolerance and `hribench algorithms`; on the Mega the linker leaves it out.
bool algorithm_continuous(AlgorithmId id);

/// Looks an algorithm up by name; returns false when there is none of that name.
bool find_algorithm(const char* name, AlgorithmId* id);

/// One instance of every algorithm: defined in algorithm_set.h, which only the code that
/// makes instances includes.
class AlgorithmSet;

}  // namespace controller
}  // namespace hribench

#endif  // HRIBENCH_CONTROLLER_ALGORITHMS_H_
