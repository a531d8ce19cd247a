# Two people close in from the left (sensor 2) and the right (sensor 5) at 0.2 m/s. Each
# answer drives the robot away from one of them and towards the other, so it oscillates
# in the corridor between them; it can escape only forward or backward, which no single
# "away from this sensor" move does.
name: two-people
duration_s: 15
robot:
  start: [0.0, 0.0]
  algorithm: base-first
humans:
  - start: [0.0, 1.6]
    path:
      - go: [0.0, 0.75]
        speed_mps: 0.2
      - wait_s: 10
  - start: [0.0, -1.6]
    radius_m: 0.22
    path:
      - go: [0.0, -0.75]
        speed_mps: 0.2
      - wait_s: 10
