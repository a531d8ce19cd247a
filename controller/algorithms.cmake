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
hribench_algorithm(CLASS NearestFirst NAME nearest-first
  HEADER include/hribench/controller/nearest_first.h SOURCES src/nearest_first.cpp
  DOC "sweep all six, answer the nearest intrusion")
hribench_algorithm(CLASS SpeedSeparation NAME ssm
  HEADER include/hribench/controller/ssm_controller.h SOURCES src/ssm_controller.cpp
  DOC "ISO/TS 15066 speed and separation: flee at a speed scaled to the margin")
hribench_algorithm(CLASS PotentialField NAME potential-field
  HEADER include/hribench/controller/potential_field.h SOURCES src/potential_field.cpp
  DOC "summed repulsion of all six, any drive")
