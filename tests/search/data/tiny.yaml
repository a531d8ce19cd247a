# A small search for the tests: a person walks in from 1.2 to 2 m at a walking pace
# slower than the robot's top speed (0.2045 m/s), straight at where the robot stands.
name: tiny
scenario:
  name: slow-approach
  duration_s: 12
  robot: {start: [0, 0], algorithm: arm-first}
  humans:
    - start: [1.5, 0.0]
      radius_m: 0.2
      path:
        - go: [0.0, 0.0]
          speed_mps: 0.15
algorithms: [arm-first]
seed: 3
budget: 24
population: 8
objective: {minimize: min_clearance_m}
vary:
  humans[0].start: {polar: {center: [0, 0], distance_m: [1.2, 2.0], bearing_deg: [0, 360]}}
  humans[0].path[0].speed_mps: {range: [0.1, 0.18]}
