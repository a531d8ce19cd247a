name: bad-value
base: ../../../scenarios/paper-s1.yaml
vary:
  humans[0].path[0].speed_mps: {grid: [0.3, -0.5]}
