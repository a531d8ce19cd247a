# Flaky sensors: every sensor loses a third of its pings (a loose ground), sensor 3 sees a
# ghost at 30 cm one ping in five, and sensor 2's readings read 10 cm short. The person
# of paper-s1 walks in along sensor 1's axis.
name: flaky-sensors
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
  - {target: "sonar[*]", type: intermittent, drop_prob: 0.33}
  - {target: "sonar[3]", type: ghost, range_m: 0.3, prob: 0.2}
  - {target: "sonar[2]", type: bias, offset_m: -0.1}
