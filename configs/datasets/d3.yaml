# D3 (thesis Sec. 3.4.2, Fig. 3.6): agile manoeuvres with drag and the periodic wind
# v_wind = 2.5 sin(pi t / 5) + 2.5 m/s, ~5k samples at 0.05 s. The same stick pilot as
# D1 (docs/pinn.md), another seed.
name: d3
description: agile manual-style flight (stick pilot), drag, periodic wind 2.5 sin(pi t/5) + 2.5 m/s
scenario: ../scenarios/pinn-d3.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: false
generator:
  type: stick
  seed: 303
  duration_s: 255
  box_min_ned_m: [-40, -40, -12]
  box_max_ned_m: [40, 40, -3]
  min_altitude_m: 3.0
  max_speed_mps: 8
  max_climb_mps: 3.0
  max_descent_mps: 1.0
  max_acceleration_mps2: 6.87
  max_vertical_acceleration_mps2: 4.0
  max_jerk_mps3: 30
  velocity_gain_per_s: 1.8
  max_yaw_rate_radps: 1.5
  max_yaw_acceleration_radps2: 4.0
  hold_min_s: 0.5
  hold_max_s: 4.0
  release_probability: 0.15
  min_speed_fraction: 0.2
  yaw_probability: 0.4
