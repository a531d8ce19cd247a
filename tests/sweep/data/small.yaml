# A small sweep for the shard, merge, resume and Slurm tests: 3 speeds x 6 runs x 2
# algorithms = 36 runs of the paper's scenario 1, with a drawn dropout, so every run
# differs and a lost, duplicated or reordered row would show.
name: small
base: ../../../scenarios/paper-s1.yaml
algorithms: [arm-first, base-first]
runs_per_point: 6
seed: 7
vary:
  humans[0].path[0].speed_mps: {grid: [0.2, 0.5, 1.0]}
  sensors.dropout_prob: {uniform: [0.0, 0.2]}
