# Scenario 2 of the paper (section III-B-2, Fig. 8): base-first, one person.
# Steps taken as 1 s apart (the paper gives no time scale):
#   steps 1-7   the person walks in at 0.1 m/s, half the robot's top speed: each
#               intrusion is answered by the base alone, it stays ahead of the person;
#   steps 7-9   the person speeds up (0.4 m/s, twice the robot's top speed): the
#               re-measure after the base move still finds them inside, so the arm
#               tilts away (step 9) and the base keeps moving away;
#   steps 9-11  the arm stays at its reaction angle while the base moves away.
name: paper-s2
duration_s: 14
seed: 1
robot:
  start: [0.0, 0.0]
  heading_deg: 0
  algorithm: base-first
  safe_distance_m: 0.5
humans:
  - start: [0.0, 1.35]         # 1.35 m to the left: in front of sensor 2 (90 deg)
    radius_m: 0.2
    path:
      - go: [0.0, 0.65]        # steps 1-7: 0.1 m/s, half the robot's top speed
        speed_mps: 0.1
      - go: [0.0, -0.15]       # steps 7-9: 0.4 m/s, twice the robot's top speed
        speed_mps: 0.4
      - wait_s: 10             # steps 9-11 and after: stands
