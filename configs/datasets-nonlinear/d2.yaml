# D2, nonlinear (issue 22): near-ground flight with drag and the Conyers ground effect as
# configs/datasets/d2.yaml (0.2-1.2 m, thesis Fig. 3.5), plus light Dryden turbulence;
# altitude and the rotor speeds are extra features.
name: d2
description: near-ground stick flight, drag, Conyers ground effect, light Dryden turbulence
scenario: ../scenarios/pinn-d2-nonlinear.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: true
rotor_speed_feature: true
generator:
  type: stick
  seed: 212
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
