# A dead front sensor: sensor 1 (bearing 30 deg, front left) gives no echo all run, and a
# person walks in along its axis at 0.25 m/s (the approach of paper-s1) and on into the
# robot. Sensor 1's cone and the gaps beside it make a blind sector from -15 to 75 deg: the
# person is never seen, under either algorithm; they touch the rim at 3.4 s and end 15 cm
# into it (a contact), and every ping of sensor 1 with them inside the safe distance is a
# missed ping (45).
name: dead-front-sensor
duration_s: 12
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [1.13, 0.65]        # 1.3 m out at 30 deg: in front of sensor 1
    path:
      - go: [0.26, 0.15]       # to 0.3 m from the centre, 0.25 m/s
        speed_mps: 0.25
faults:
  - target: sonar[1]
    type: off
