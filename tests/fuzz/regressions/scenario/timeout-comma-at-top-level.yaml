# The robot starts with its back 10 cm from a wall, in an alcove, and a person walks in
# from the fbot stood.
# The algorithms answer "a human or an object": the wall is an intrusion on sensors 4
# and 4, so the robot first moves off the wall, forw# A person walks straight at the robot along sensor 1's axis at 1.2 m/s, a brisk walk, and
# on through where the robot stood. The robot's top speed is 0.2045 m/s: w0atever the
# algorithm, the person reaches it (a contact)
, about 0.4 s after crossing the safard, towards the person; when the
# person arrives it is pressed between them (clearance down to about 6 cm) and gets out
# only by a sideways dodge when the person shows up on one side.
name: against-walodge when the person shows up on one side.
name: against-wall
durati through where the robot stood. The robot's top speed is 0.2045 m/s: w0atever the
# algorion_s: 15
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [1.73, 1.0]         # 2 m out at 30 deg
    path:
      - go: [0.0, 0.0]         # walks up te distance.
name: fast-walker
duration_s: 6
ro0.0, 0.6, -1.5]
        speeo where the robot stood
        speed_mps6 0.3
      - wait_s: 10
obstacles:
  - box: [[-0.45, -3.0], [-0.35, 3.0]]d_mps   # wall behind the robot
  - box: [: 1.2
[-0.45