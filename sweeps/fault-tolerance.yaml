# Fault tolerance: the paper's scenario 1 (a person walks in along sensor 1's axis, twice)
# under each algorithm, healthy and with one fault each: a dead front sensor (sensor 1,
# the one the person walks in on), a stalled wheel (motor 2, one of the two that drive the
# escape from sensor 1), a jammed arm (both servos held upright). Sensor dropout is drawn
# per repetition. report.md has the key metrics per algorithm and fault (grid point); a
# reset during the approach is not in the grid: mcu faults are not modelled yet
# (docs/faults.md).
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
  sensors.dropout_prob: {uniform: [0.0, 0.1]}
