# The issue's example: the paper's scenario 1 with the walker's first approach at four
# speeds, sensor dropout drawn per repetition, and the walker's start jittered in a disc.
# Run: hribench sweep sweeps/approach-speed.yaml --out out/approach-speed
name: approach-speed
base: ../scenarios/paper-s1.yaml    # relative to this file
algorithms: [arm-first, base-first]
runs_per_point: 20                  # repetitions of each grid point (seeds)
seed: 1
vary:
  humans[0].path[0].speed_mps: {grid: [0.1, 0.3, 0.6, 1.2]}
  sensors.dropout_prob: {uniform: [0.0, 0.1]}
  humans[0].start: {around: [2.0, 0.0], radius_m: 0.3}
