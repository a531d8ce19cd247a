# The issue's example, as written: the fast walker (scenarios/fast-walker.yaml) may start
# anywhere 1 to 3 m from the robot, walk to any point within 0.3 m of where the robot
# stands, at any walking speed up to 1.6 m/s, and be of any body radius from 5 to 25 cm.
# The search looks for the least clearance the person can force on each algorithm.
# Run: hribench search searches/blind-spot.yaml --out out/search-blind-spot
name: blind-spot
base: ../scenarios/fast-walker.yaml      # relative to this file
algorithms: [arm-first, base-first]
seed: 1
budget: 400                              # runs per algorithm
objective: {minimize: min_clearance_m}   # or {maximize: contact_time_s}; any numeric summary.json metric
vary:
  humans[0].start: {polar: {center: [0, 0], distance_m: [1.0, 3.0], bearing_deg: [0, 360]}}
  humans[0].path[0].go: {polar: {center: [0, 0], distance_m: [0.0, 0.3], bearing_deg: [0, 360]}}
  humans[0].path[0].speed_mps: {range: [0.1, 1.6]}
  humans[0].radius_m: {range: [0.05, 0.25]}
