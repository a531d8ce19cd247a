#include "hribench/controller/algorithms.h"

namespace hribench {
namespace controller {
namespace {

struct Entry {
  const char* name;
  const char* description;
};

constexpr Entry kEntries[kNumAlgorithms] = {
#define HRIBENCH_ALGORITHM_ENTRY(cls, name, doc) {name, doc},
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_ENTRY)
#undef HRIBENCH_ALGORITHM_ENTRY
};

bool same(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

}  // namespace

const char* algorithm_name(AlgorithmId id) {
  return kEntries[static_cast<uint8_t>(id)].name;
}

const char* algorithm_description(AlgorithmId id) {
  return kEntries[static_cast<uint8_t>(id)].description;
}

bool find_algorithm(const char* name, AlgorithmId* id) {
  for (uint8_t i = 0; i < kNumAlgorithms; ++i) {
    if (same(name, kEntries[i].name)) {
      *id = static_cast<AlgorithmId>(i);
      return true;
    }
  }
  return false;
}

ParamTable algorithm_params(AlgorithmId id) {
  switch (id) {
#define HRIBENCH_ALGORITHM_PARAMS(cls, name, doc) \
  case AlgorithmId::k##cls:                       \
    return cls::param_table();
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_PARAMS)
#undef HRIBENCH_ALGORITHM_PARAMS
    default:
      break;
  }
  return ParamTable{nullptr, 0};  // unreachable for a valid id
}

const ParamText* algorithm_param_text(AlgorithmId id) {
  switch (id) {
#define HRIBENCH_ALGORITHM_TEXT(cls, name, doc) \
  case AlgorithmId::k##cls:                     \
    return cls::param_text();
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_TEXT)
#undef HRIBENCH_ALGORITHM_TEXT
    default:
      break;
  }
  return nullptr;
}

Algorithm& AlgorithmSet::get(AlgorithmId id) {
  switch (id) {
#define HRIBENCH_ALGORITHM_CASE(cls, name, doc) \
  case AlgorithmId::k##cls:                     \
    return cls##_;
    HRIBENCH_ALGORITHMS(HRIBENCH_ALGORITHM_CASE)
#undef HRIBENCH_ALGORITHM_CASE
    default:
      break;
  }
  return ArmFirst_;  // unreachable for a valid id; keeps the function total
}

}  // namespace controller
}  // namespace hribench
