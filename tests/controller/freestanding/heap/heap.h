// Not a valid algorithm on purpose: it allocates its readings with new[] (line 17).
#ifndef HEAP_TEST_HEAP_H_
#define HEAP_TEST_HEAP_H_

#include <stdint.h>

#include "hribench/controller/algorithm.h"

namespace heap_test {

#define HEAP_TEST_PARAMS(X) X(kNothing, "nothing_mm", "mm", 1, 0, 2, nullptr, "unused")
HRIBENCH_DECLARE_PARAMS(HeapParam, kHeapParams, HEAP_TEST_PARAMS)

class Heap final : public hribench::controller::Algorithm {
 public:
  void begin(hribench::controller::Board&, const hribench::controller::ParamValues&) override {
    readings_ = new uint16_t[6];
  }
  void loop(hribench::controller::Board&) override {}
  static hribench::controller::ParamTable param_table() { return kHeapParams; }
  static const hribench::controller::ParamText* param_text() { return kHeapParamsText; }

 private:
  uint16_t* readings_ = nullptr;
};

}  // namespace heap_test

#endif  // HEAP_TEST_HEAP_H_
