# The league: every algorithm on one fixed battery of approaches, paired, against arm-first.
# A walker starts 1.5 m out at one of 24 bearings, every 15 deg over the full circle: the six
# sensor axes (30 + 60 k deg), the six gaps between cones (60 k deg) and the twelve bearings
# half-way between, and walks straight at where the robot stands, at six speeds from 0.1 m/s
# (slower than the robot's 0.2045 m/s) to 1.6 m/s (ISO 13855's walking speed), with range
# noise and dropout drawn per repetition. scripts/league runs this sweep and one per
# shipped scenario and regenerates docs/league.md (ranked table and prose).
# Run: scripts/league build/hribench   (or hribench sweep sweeps/league.yaml --out out/league)
name: league
scenario:
  name: league-approach
  duration_s: 12
  robot:
    start: [0.0, 0.0]
    algorithm: arm-first
  humans:
    - start: [1.5, 0.0]
      path:
        - go: [0.0, 0.0]         # straight at where the robot stood, then stands there
          speed_mps: 0.5
algorithms: [arm-first, base-first, nearest-first, ssm, potential-field]
baseline: arm-first
runs_per_point: 3
seed: 10
vary:
  humans[0].path[0].speed_mps: {grid: [0.1, 0.2, 0.4, 0.8, 1.2, 1.6]}
  humans[0].start:
    grid: [
      [1.500, 0.000], [1.449, 0.388], [1.299, 0.750], [1.061, 1.061],
      [0.750, 1.299], [0.388, 1.449], [0.000, 1.500], [-0.388, 1.449],
      [-0.750, 1.299], [-1.061, 1.061], [-1.299, 0.750], [-1.449, 0.388],
      [-1.500, 0.000], [-1.449, -0.388], [-1.299, -0.750], [-1.061, -1.061],
      [-0.750, -1.299], [-0.388, -1.449], [0.000, -1.500], [0.388, -1.449],
      [0.750, -1.299], [1.061, -1.061], [1.299, -0.750], [1.449, -0.388]
    ]
  sensors.noise_sd_m: {uniform: [0.0, 0.01]}
  sensors.dropout_prob: {uniform: [0.0, 0.1]}
