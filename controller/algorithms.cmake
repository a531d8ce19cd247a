# The built-in algorithms, one hribench_algorithm() call each (cmake/algorithm_registry.cmake
# says what the keys mean). To add one: write its header and source in controller/ and add
# its call here, below the others; nothing else lists it. The order is the order of the ids;
# the paper's two stay first.
hribench_algorithm(CLASS ArmFirst NAME arm-first
  HEADER include/hribench/controller/paper_algorithms.h SOURCES src/paper_algorithms.cpp
  DOC "Algorithm 1: tilt the arm away, then move the base")
hribench_algorithm(CLASS BaseFirst NAME base-first
  HEADER include/hribench/controller/paper_algorithms.h SOURCES src/paper_algorithms.cpp
  DOC "Algorithm 2: move the base away, then tilt the arm")
