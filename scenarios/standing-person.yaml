# A person stands 30 cm from the rim on the robot's left (sensor 2), and stays.
# Expect: one answer (arm and base under arm-first, base and maybe arm under base-first),
# the robot backs straight off to the right (+M, 270 deg) until the person is beyond the
# safe distance, then halts and sets the arm upright. No contact.
name: standing-person
duration_s: 8
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [0.0, 0.75]         # centre 0.75 m away: 0.75 - 0.25 rim - 0.20 body = 0.30 m
