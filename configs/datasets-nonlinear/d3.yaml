# D3, nonlinear (issue 22): the thesis's periodic wind v_wind = 2.5 sin(pi t / 5) + 2.5 m/s
# (Fig. 3.6) with Dryden turbulence on top, flown by the aggressive pilot of d1.yaml of
# this directory (12 m/s, 45 deg tilt); the rotor speeds are extra features.
name: d3
description: aggressive stick flight to 12 m/s and 45 deg, drag, periodic wind 2.5 sin(pi t/5) + 2.5 m/s, Dryden turbulence
scenario: ../scenarios/pinn-d3-nonlinear.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: false
rotor_speed_feature: true
generator:
  type: stick
  seed: 313
  duration_s: 255
  box_min_ned_m: [-60, -60, -15]
  box_max_ned_m: [60, 60, -3]
  min_altitude_m: 3.0
  max_speed_mps: 12
  max_climb_mps: 3.0
  max_descent_mps: 1.0
  max_acceleration_mps2: 9.81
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
