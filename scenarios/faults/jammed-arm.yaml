# A jammed arm: both servos hold upright from the start. A person walks in along sensor 1's
# axis at 0.25 m/s (the approach of paper-s1). Arm-first still commands the arm first and
# waits its arm hold before it re-measures and drives the base: the arm commands count as
# answers, but both servos stay at 90 deg all run (trace.csv), so only the base gets the
# robot clear.
name: jammed-arm
duration_s: 12
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [1.13, 0.65]
    path:
      - go: [0.26, 0.15]
        speed_mps: 0.25
faults:
  - target: servo[1]
    type: jam
  - target: servo[2]
    type: jam
