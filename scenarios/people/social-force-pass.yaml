# A social-force walker crosses the room 0.6 m to the side of the standing robot, at its
# desired 1.2 m/s, and steers round it. Expect: no contact; the walker's path bends away
# from the robot as it passes (path panel) and it reaches [-4, 0.6].
name: social-force-pass
duration_s: 10
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [4.0, 0.6]
    model: social-force
    path:
      - go: [-4.0, 0.6]
