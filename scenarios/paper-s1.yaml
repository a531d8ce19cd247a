# Scenario 1 of the paper (section III-B-1, Fig. 7): arm-first, one person.
# The paper gives no time scale or coordinates; we take its numbered steps as 1 s apart
# and place the person so the text's events happen at the text's steps:
#   steps 1-7   the person walks in along sensor 1's axis (30 deg) and keeps coming:
#               the arm tilts away (step 2), then the base backs off;
#   steps 8-10  the person stands; the robot gets clear, halts, the arm returns upright;
#   steps 11-19 the person comes in again (arm at step 11, then the base); at step 15 they
#               side-step into the gap ahead of the robot between the cones of sensors 1
#               and 6, where the robot loses them (steps 15-16), then step back into view.
# The path is scripted in the world frame around where the robot's escape takes it.
# See docs/scenarios.md for the choices.
name: paper-s1
duration_s: 20
seed: 1
robot:
  start: [0.0, 0.0]
  heading_deg: 0
  algorithm: arm-first
  safe_distance_m: 0.5
humans:
  - start: [1.13, 0.65]        # 1.3 m out at 30 deg: in front of sensor 1
    radius_m: 0.2
    path:
      - go: [0.26, 0.15]       # steps 1-4: straight at the robot at 0.25 m/s, faster
        speed_mps: 0.25        #   than its 0.2 m/s, so it stays inside the safe distance
      - wait_s: 6              # steps 5-10: stands; the robot gets clear and halts
      - go: [-0.61, -0.35]     # steps 11-14: after the robot again, along the same line
        speed_mps: 0.25
      - go: [-0.61, -0.75]     # step 15: a quick side step into the gap ahead of the
        speed_mps: 0.8         #   robot, between the cones of sensors 1 and 6
      - wait_s: 1.5            # steps 15-16: unseen, though inside the safe distance
      - go: [-0.77, -0.45]     # step 17: back into sensor 1's cone
        speed_mps: 0.3
      - go: [-1.2, -0.7]       # steps 18-19: after the robot
        speed_mps: 0.25
