#include "hribench/controller/algorithms.h"

#include "hribench/controller/algorithm_list.h"  // generated (cmake/algorithm_registry.cmake)
#include "hribench/controller/algorithm_set.h"

namespace hribench {
namespace controller {
namespace {

struct Entry {
  const char* name;
  const char* description;
};

constexpr Entry kEntries[HRIBENCH_ALGORITHM_COUNT] = {
#define HRIBENCH_ALGORITHM_ENTRY(index, cls, name, doc) {name, doc},
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_ENTRY)
#undef HRIBENCH_ALGORITHM_ENTRY
};

constexpr bool same(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

// AlgorithmId names the paper's two; the registry checks their place at configure time,
// this checks it again where the ids are made
static_assert(same(kEntries[static_cast<uint8_t>(AlgorithmId::kArmFirst)].name, "arm-first"),
              "arm-first must be id 0");
static_assert(same(kEntries[static_cast<uint8_t>(AlgorithmId::kBaseFirst)].name, "base-first"),
              "base-first must be id 1");

}  // namespace

const uint8_t kNumAlgorithms = HRIBENCH_ALGORITHM_COUNT;

const char* algorithm_name(AlgorithmId id) {
  return kEntries[static_cast<uint8_t>(id)].name;
}

const char* algorithm_description(AlgorithmId id) {
  return kEntries[static_cast<uint8_t>(id)].description;
}

bool find_algorithm(const char* name, AlgorithmId* id) {
  for (uint8_t i = 0; i < HRIBENCH_ALGORITHM_COUNT; ++i) {
    if (same(name, kEntries[i].name)) {
      *id = static_cast<AlgorithmId>(i);
      return true;
    }
  }
  return false;
}

ParamTable algorithm_params(AlgorithmId id) {
  switch (static_cast<uint8_t>(id)) {
#define HRIBENCH_ALGORITHM_PARAMS(index, cls, name, doc) \
  case index:                                            \
    return cls::param_table();
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_PARAMS)
#undef HRIBENCH_ALGORITHM_PARAMS
    default:
      break;
  }
  return ParamTable{nullptr, 0};  // unreachable for a valid id
}

const ParamText* algorithm_param_text(AlgorithmId id) {
  switch (static_cast<uint8_t>(id)) {
#define HRIBENCH_ALGORITHM_TEXT(index, cls, name, doc) \
  case index:                                          \
    return cls::param_text();
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_TEXT)
#undef HRIBENCH_ALGORITHM_TEXT
    default:
      break;
  }
  return nullptr;
}

AlgorithmCosts algorithm_costs(AlgorithmId id, const ParamValues& params) {
  switch (static_cast<uint8_t>(id)) {
#define HRIBENCH_ALGORITHM_COSTS(index, cls, name, doc) \
  case index:                                           \
    return cls::mega_costs(params);
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_COSTS)
#undef HRIBENCH_ALGORITHM_COSTS
    default:
      break;
  }
  return AlgorithmCosts();  // unreachable for a valid id
}

bool algorithm_continuous(AlgorithmId id) {
  switch (static_cast<uint8_t>(id)) {
#define HRIBENCH_ALGORITHM_CONTINUOUS(index, cls, name, doc) \
  case index:                                                \
    return cls::continuous_drive();
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_CONTINUOUS)
#undef HRIBENCH_ALGORITHM_CONTINUOUS
    default:
      break;
  }
  return false;  // unreachable for a valid id
}

Algorithm& AlgorithmSet::get(AlgorithmId id) {
  switch (static_cast<uint8_t>(id)) {
#define HRIBENCH_ALGORITHM_CASE(index, cls, name, doc) \
  case index:                                          \
    return a##index##_;
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_CASE)
#undef HRIBENCH_ALGORITHM_CASE
    default:
      break;
  }
  return a0_;  // unreachable for a valid id; keeps the function total
}

}  // namespace controller
}  // namespace hribench
