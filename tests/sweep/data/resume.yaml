# A sweep long enough (1,500 runs, about a second on 2 cores) to be killed in the
# middle by the kill-and-resume tests.
name: resume
base: ../../../scenarios/paper-s1.yaml
algorithms: [arm-first, base-first]
runs_per_point: 250
seed: 2
vary:
  humans[0].path[0].speed_mps: {grid: [0.2, 0.5, 1.0]}
  sensors.dropout_prob: {uniform: [0.0, 0.2]}
