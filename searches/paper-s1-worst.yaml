# The worst the paper's scenario 1 person can do, within plausible limits: where they start
# (1 to 2 m out, any bearing), how fast they first walk in (0.1 to 0.8 m/s, the paper
# scenario's speeds), how long they stand (0 to 6 s), and where they side-step to (any
# point 0.5 to 1.2 m from the robot's start, at 0.1 to 0.8 m/s). The objective is the
# failure of steps 15-16 of the paper: time a person spends inside the safe distance while
# the robot stands at rest, not answering them (time_unsafe_at_rest_s, maximised).
# Run: hribench search searches/paper-s1-worst.yaml --out out/search-paper-s1
name: paper-s1                           # the worst cases are paper-s1-worst-ALGORITHM
base: ../scenarios/paper-s1.yaml         # relative to this file
algorithms: [arm-first, base-first]
seed: 1
budget: 200                              # runs per algorithm
objective: {maximize: time_unsafe_at_rest_s}
vary:
  humans[0].start: {polar: {center: [0, 0], distance_m: [1.0, 2.0], bearing_deg: [0, 360]}}
  humans[0].path[0].speed_mps: {range: [0.1, 0.8]}
  humans[0].path[1].wait_s: {range: [0.0, 6.0]}
  humans[0].path[3].go: {polar: {center: [0, 0], distance_m: [0.5, 1.2], bearing_deg: [0, 360]}}
  humans[0].path[3].speed_mps: {range: [0.1, 0.8]}
