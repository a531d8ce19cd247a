# How fast may a person walk at the robot before it cannot get away? The fast-walker
# scenario (a straight approach along sensor 1's axis, on a path through where the robot stands; the
# walker stops at the contact)
# at five walking speeds, with range noise and dropout drawn per repetition. The robot's
# top speed is 0.2045 m/s: slower walkers never reach it, a 1.2 m/s walker always does.
# Run: hribench sweep sweeps/walker-speed.yaml --out out/walker-speed
name: walker-speed
base: ../scenarios/fast-walker.yaml
algorithms: [arm-first, base-first]
runs_per_point: 20
seed: 3
vary:
  duration_s: {grid: [30]}          # one value: long enough for the slowest walker
  humans[0].path[0].speed_mps: {grid: [0.1, 0.2, 0.3, 0.6, 1.2]}
  sensors.noise_sd_m: {uniform: [0.0, 0.01]}
  sensors.dropout_prob: {uniform: [0.0, 0.1]}
