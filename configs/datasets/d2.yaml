# D2 (thesis Sec. 3.4.2, Fig. 3.5): near-ground flight with drag and the Conyers ground
# effect, ~6k samples at 0.05 s. Altitudes 0.2-1.2 m (z/R = 1.7-10.5 for R = 0.1143 m:
# the range where the Conyers model departs from out-of-ground-effect thrust); altitude
# is an extra input feature. The stick pilot of D1, gentler near the ground (a pilot
# skimming the floor does not fly at 8 m/s; the thesis gives no speed for D2).
name: d2
description: near-ground manual-style flight (stick pilot), drag, Conyers ground effect
scenario: ../scenarios/pinn-d2.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: true
generator:
  type: stick
  seed: 202
  duration_s: 305
  box_min_ned_m: [-15, -15, -1.2]
  box_max_ned_m: [15, 15, -0.2]
  min_altitude_m: 0.2
  max_speed_mps: 3
  max_climb_mps: 0.5
  max_descent_mps: 0.5
  max_acceleration_mps2: 4.0
  max_vertical_acceleration_mps2: 2.0
  max_jerk_mps3: 20
  velocity_gain_per_s: 1.8
  max_yaw_rate_radps: 1.5
  max_yaw_acceleration_radps2: 4.0
  hold_min_s: 0.5
  hold_max_s: 4.0
  release_probability: 0.15
  min_speed_fraction: 0.2
  yaw_probability: 0.4
