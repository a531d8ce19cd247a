# Scripted vs reactive people: the walker-speed approach (a person walking at the robot
# along sensor 1's axis, on a path through where it stands) with the walker scripted, as a
# social-force person and as an ORCA person, at two speeds, for both algorithms. The
# scripted walker stops at the contact; the reactive ones steer round the robot.
# Run: hribench sweep sweeps/people-models.yaml --out out/people-models
name: people-models
base: ../scenarios/fast-walker.yaml
algorithms: [arm-first, base-first]
runs_per_point: 5
seed: 9
vary:
  humans[0].model: {grid: [scripted, social-force, orca]}
  humans[0].path[0].speed_mps: {grid: [0.6, 1.2]}
  sensors.noise_sd_m: {uniform: [0.0, 0.01]}
