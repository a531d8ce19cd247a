# A person walks straight at the robot along sensor 1's axis at 1.2 m/s, a brisk walk, on a
# path through where the robot stood. The robot's top speed is 0.2045 m/s: whatever the
# algorithm, the person reaches it (a contact), about 0.4 s after crossing the safe distance,
# and then stays at the contact (bodies are solid) while its path leads on into the robot.
name: fast-walker
duration_s: 6
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [2.6, 1.5]          # 3 m out at 30 deg
    path:
      - go: [-2.6, -1.5]
        speed_mps: 1.2
