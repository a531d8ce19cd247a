# A user algorithm that allocates with new[]: the build must stop at the freestanding check
# with "line N: the Mega build has no heap (new[])" (freestanding_check_test.sh).
hribench_algorithm(CLASS heap_test::Heap NAME heap-test HEADER heap.h SOURCES heap.cpp
  DOC "Allocates on the heap: must not build for the Mega")
