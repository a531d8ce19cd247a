name: fast-walker
duration_s: 6
seed: 1
log_period_s: 0.01
robot:
  start: [0, 0]
  heading_deg: 0
  algorithm: arm-first
  safe_distance_m: 0.5
  arm_mapping: geometric
  arm_hold_s: 0.2
  base_hold_s: 0.5
humans:
  - start: [2.6, 1.5]
    radius_m: 0.2
    path:
      - go: [-2.6, -1.5]
        speed_mps: 1.2
obstacles:
  []
sensors:
  ring_radius_m: 0.25
  cone_deg: 30
  min_range_m: 0.02
  max_range_m: 4
  resolution_m: 0.003
  temperature_c: 20
  noise_sd_m: 0
  dropout_prob: 0
  no_echo_s: 0.038
  trigger_s: 1e-05
  burst_s: 0.0002
platform:
  base_radius_m: 0.25
  wheel_radius_m: 0.2
  top_speed_mps: 0.2045
  spin_up_tau_s: 0.079
  spin_down_tau_s: 0
  arm_length_m: 0.21
  footprint_radius_m: 0.15
  servo_speed_dps: 300
