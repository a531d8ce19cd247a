# The robot starts with its back 10 cm from a wall, in an alcove, and a person walks in
# from the front along sensor 1's axis at 0.3 m/s and on to where the robot stood.
# The algorithms answer "a human or an object": the wall is an intrusion on sensors 3
# and 4, so the robot first moves off the wall, forward, towards the person; when the
# person arrives it is pressed between them (clearance down to about 6 cm) and gets out
# only by a sideways dodge when the person shows up on one side.
name: against-wall
duration_s: 15
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [1.73, 1.0]         # 2 m out at 30 deg
    path:
      - go: [0.0, 0.0]         # walks up to where the robot stood
        speed_mps: 0.3
      - wait_s: 10
obstacles:
  - box: [[-0.45, -3.0], [-0.35, 3.0]]   # wall behind the robot
  - box: [[-0.45, 3.0], [3.0, 3.1]]      # side walls of the alcove
  - box: [[-0.45, -3.1], [3.0, -3.0]]
