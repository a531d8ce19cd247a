# A search whose answer is known. A person (body radius 0.2 m, as in `hribench coverage`)
# walks straight at the robot's centre from 1 to 2 m away, at any bearing, no faster than
# 0.2 m/s: slower than the robot's 0.2045 m/s, so a robot that sees them in time always gets
# away. Only a person who comes in along one of the six blind gaps between the sonar cones
# (13.6 deg wide at the 0.5 m safe distance, centred on 0, 60, ..., 300 deg:
# docs/coverage.md) gets close unseen. The search should find such a bearing;
# scripts/search-vs-random compares it with random search over ten seeds (docs/search.md).
# Run: hribench search searches/blind-spot-gap.yaml --out out/search-blind-spot-gap
name: blind-spot-gap
scenario:
  name: slow-approach
  duration_s: 15
  seed: 1
  robot: {start: [0, 0], heading_deg: 0, algorithm: arm-first, safe_distance_m: 0.5}
  humans:
    - start: [1.5, 0.0]
      radius_m: 0.2
      path:
        - go: [0.0, 0.0]        # straight at where the robot stands
          speed_mps: 0.15
algorithms: [arm-first, base-first]
seed: 1
budget: 200                     # runs per algorithm
population: 20                  # 10 iterations of 20
objective: {minimize: min_clearance_m}
vary:
  humans[0].start: {polar: {center: [0, 0], distance_m: [1.0, 2.0], bearing_deg: [0, 360]}}
  humans[0].path[0].speed_mps: {range: [0.05, 0.2]}
