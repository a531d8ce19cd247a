# A threatening person walks past the robot 2.5 m to its left; when it notices the robot it
# cuts in front of it and stands in its way, 1.4 m ahead of the robot's rim along its
# heading (+x), for behavior_duration_s, then goes on. Expect: the path bends from y = 2.5
# down to about [1.85, 0] and back; no contact.
name: threatening
duration_s: 20
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [4.0, 2.5]
    model: social-force
    behavior: threatening
    behavior_duration_s: 8
    path:
      - go: [-4.0, 2.5]
