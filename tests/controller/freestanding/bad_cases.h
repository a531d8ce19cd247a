// One construct the Mega cannot run per case, for freestanding_check_test.sh: compiled with
// -DCASE_<NAME>, each must fail the freestanding check with its rule in plain words. The
// line of each construct is what the message must name (the test greps "line N").
#ifndef HRIBENCH_TESTS_FREESTANDING_BAD_CASES_H_
#define HRIBENCH_TESTS_FREESTANDING_BAD_CASES_H_

#include <stdint.h>

#if defined(CASE_VECTOR_INCLUDE)
#include <vector>  // line 10
#elif defined(CASE_STD_VECTOR)
inline int first(const std::vector<int>& v) { return v[0]; }  // line 12
#elif defined(CASE_NEW)
inline int* make_one() { return new int(1); }  // line 14
#elif defined(CASE_NEW_ARRAY)
inline int16_t* make_buffer(uint8_t n) { return new int16_t[n]; }  // line 16
#elif defined(CASE_DELETE)
inline void drop(int* p) { delete p; }  // line 18
#elif defined(CASE_THROW)
inline void fail_hard() { throw 1; }  // line 20
#elif defined(CASE_TRY)
inline int guarded() { try { return 1; } catch (...) { return 0; } }  // line 22
#endif

#endif  // HRIBENCH_TESTS_FREESTANDING_BAD_CASES_H_
