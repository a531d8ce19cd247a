# A scared person walks at the robot along its heading (sensor 1) on a path through it. Once
# the robot is within 3 m and in view, its repulsion is 20 times stronger: the person veers
# off and keeps its distance. Expect: the person never comes within 1 m of the robot's rim
# (min clearance > 1 m in summary.json), no contact.
name: scared
duration_s: 15
robot:
  start: [0.0, 0.0]
  algorithm: arm-first
humans:
  - start: [4.0, 0.5]
    model: social-force
    behavior: scared
    desired_speed_mps: 1.0
    path:
      - go: [-4.0, 0.5]
