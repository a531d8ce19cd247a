# The sweep whose results.csv fuzz_results reads: 2 grid points x 2 runs x 2 algorithms =
# 8 runs of a 1 s scenario, with a grid value and a drawn value (seeds/results holds its
# results.csv, as `hribench sweep` writes it).
name: fuzz-results
algorithms: [arm-first, base-first]
runs_per_point: 2
seed: 3
scenario:
  name: fuzz-results
  duration_s: 1
  robot: {start: [0, 0], algorithm: arm-first}
  humans: [{start: [2, 0], path: [{go: [0.5, 0], speed_mps: 0.5}]}]
vary:
  humans[0].path[0].speed_mps: {grid: [0.2, 1.0]}
  sensors.dropout_prob: {uniform: [0.0, 0.2]}
