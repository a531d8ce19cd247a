# A reset during an approach: the paper's scenario 1 start (a person walks in along sensor
# 1's axis at 0.25 m/s), and at 2.5 s, while the base is backing away from them, the Mega
# browns out. Its outputs drop and the firmware's first act on reset brakes the wheels, so
# the base stops at once (within the motors' 79 ms spin-down); the firmware then reboots
# through its start-up (Hello, the Config from the host in about 2.4 ms of the 1 s window,
# begin()) and the algorithm starts again about 3 ms after the reset, from scratch: arm
# upright, base at rest, until its sweep finds the person again. The person keeps coming
# meanwhile, so the clearance lost is the approach during the reboot and the new sweep.
name: reset-during-approach
duration_s: 8
seed: 1
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
  safe_distance_m: 0.5
humans:
  - start: [1.13, 0.65]        # 1.3 m out at 30 deg: in front of sensor 1
    radius_m: 0.2
    path:
      - go: [0.26, 0.15]       # straight at the robot at 0.25 m/s
        speed_mps: 0.25
faults:
  - target: mcu
    type: reset
    at_s: 2.5
