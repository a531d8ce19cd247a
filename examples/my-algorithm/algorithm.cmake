# The one line that registers this directory's algorithm with hribench
# (cmake -S . -B build -DHRIBENCH_USER_ALGORITHMS=examples/my-algorithm).
hribench_algorithm(CLASS my_algorithm::BackOff NAME back-off HEADER back_off.h
  SOURCES back_off.cpp DOC "Example (examples/my-algorithm): back the base away from the nearest reading")
