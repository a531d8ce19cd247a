// Forced into every translation unit of the controller_avr check (avr-g++ -include), before
// anything else: it turns what the Mega cannot run into an error at the line that uses it,
// where avr-g++ alone would accept it and only the firmware link would fail (an undefined
// operator new[]). cmake/avr_freestanding_check.cmake puts the result in plain words.
// The deprecation is made an error by -Werror=deprecated-declarations.
typedef __SIZE_TYPE__ hribench_freestanding_size_t_;
__attribute__((deprecated("the Mega build has no heap (new)"))) void* operator new(
    hribench_freestanding_size_t_);
__attribute__((deprecated("the Mega build has no heap (new[])"))) void* operator new[](
    hribench_freestanding_size_t_);
__attribute__((deprecated("the Mega build has no heap (delete)"))) void operator delete(void*);
__attribute__((deprecated("the Mega build has no heap (delete[])"))) void operator delete[](void*);
