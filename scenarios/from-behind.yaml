# A person comes up from straight behind (180 deg) at 0.3 m/s. Behind is the gap between
# the cones of sensors 3 (150 deg) and 4 (210 deg): the robot sees the person only once
# the body reaches into one of those cones, well inside the safe distance.
name: from-behind
duration_s: 12
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [-2.0, 0.0]
    path:
      - go: [-0.5, 0.0]        # stops with the body 5 cm from where the rim was
        speed_mps: 0.3
      - wait_s: 6
