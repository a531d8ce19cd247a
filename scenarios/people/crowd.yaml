# A crowd of six social-force walkers crosses a 6 m wide room, three each way, past the
# robot in the middle, in lanes 0.8 m and more from its centre. Expect: the walkers weave round each other and the robot; nobody
# presses into anybody (overlap never beyond 1 mm); every walker reaches the far side.
name: crowd
duration_s: 20
robot:
  start: [0.0, 0.0]
  algorithm: base-first
humans:
  - {start: [-4.5, 2.0], model: social-force, desired_speed_mps: 1.1, path: [{go: [4.5, 2.0]}]}
  - {start: [-4.5, 0.8], model: social-force, desired_speed_mps: 1.2, path: [{go: [4.5, 0.8]}]}
  - {start: [-4.5, -1.4], model: social-force, desired_speed_mps: 1.3, path: [{go: [4.5, -1.4]}]}
  - {start: [4.5, 1.4], model: social-force, desired_speed_mps: 1.2, path: [{go: [-4.5, 1.4]}]}
  - {start: [4.5, -0.8], model: social-force, desired_speed_mps: 1.0, path: [{go: [-4.5, -0.8]}]}
  - {start: [4.5, -2.1], model: social-force, desired_speed_mps: 1.2, path: [{go: [-4.5, -2.1]}]}
obstacles:
  - box: [[-6.0, 3.0], [6.0, 3.2]]
  - box: [[-6.0, -3.2], [6.0, -3.0]]
