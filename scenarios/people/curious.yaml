# A curious person walks past the robot; when it notices the robot (within 4 m, in view) it
# walks up to it and stops 1.5 m from the robot's rim, for behavior_duration_s, then goes on.
# Expect: the person stands still with a clearance of about 1.5 m (min clearance 1.3 - 1.7
# m), no contact; the robot, with nobody within its 0.5 m safe distance, stays put.
name: curious
duration_s: 20
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [4.0, 3.0]
    model: social-force
    behavior: curious
    behavior_duration_s: 10
    path:
      - go: [-4.0, 3.0]
