# A stalled wheel: motor 1 locks at the start. A person stands 30 cm from the rim on the
# robot's left (sensor 2, as in standing-person); the escape to the right (+M) drives
# wheels 1 and 2, so with wheel 1 locked only wheel 2 pushes: the base curves (turning at
# about 17 deg/s) instead of backing straight off, and the sensors see the person from a
# turning robot.
name: stalled-wheel
duration_s: 8
robot:
  start: [0.0, 0.0]
  algorithm: base-first
humans:
  - start: [0.0, 0.75]
faults:
  - target: motor[1]
    type: stall
