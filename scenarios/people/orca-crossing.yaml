# Two ORCA walkers swap places head on, 2.5 m beside the robot, at CrowdNav's 1 m/s.
# Expect: they sidestep each other (each takes half the avoidance) and never touch; the
# robot, 2 m and more from both, stays put. No contact with the robot either.
name: orca-crossing
duration_s: 10
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [-3.5, 2.5]
    model: orca
    path:
      - go: [3.5, 2.5]
  - start: [3.5, 2.5]
    model: orca
    path:
      - go: [-3.5, 2.5]
