# Fault tolerance: the paper's scenario 1 (a person walks in along sensor 1's axis, twice)
# under each algorithm, healthy and with one fault each: a dead front sensor (sensor 1,
# the one the person walks in on), a stalled wheel (motor 2, one of the two that drive the
# escape from sensor 1), a jammed arm (both servos held upright), a reset of the Mega at
# 2.5 s, while the base backs away from the person's first approach (a brown-out: the
# base stops, the firmware reboots and starts its algorithm again). Sensor dropout is
# drawn per repetition. report.md has the key metrics per algorithm and fault (grid
# point); docs/faults.md has what each does.
# Run: hribench sweep sweeps/fault-tolerance.yaml --out out/fault-tolerance
name: fault-tolerance
base: ../scenarios/paper-s1.yaml
algorithms: [arm-first, base-first]
runs_per_point: 5
seed: 11
vary:
  faults:
    grid:
      - []
      - [{target: "sonar[1]", type: off}]
      - [{target: "motor[2]", type: stall}]
      - [{target: "servo[1]", type: jam}, {target: "servo[2]", type: jam}]
      - [{target: mcu, type: reset, at_s: 2.5}]
  sensors.dropout_prob: {uniform: [0.0, 0.1]}
