# D1, nonlinear (issue 22): the stick pilot of configs/datasets/d1.yaml flown to PX4's
# limits, not its manual-mode defaults: horizontal speed up to 12 m/s (PX4
# MPC_XY_VEL_MAX default), tilt up to 45 deg (a = g tan 45 deg; PX4 MPC_TILTMAX_AIR
# default), so at full tilt the rotors need ~70 % of their thrust and saturate in turns;
# in Dryden turbulence with step gusts (scenario). The rotors' speeds are an extra
# feature (rotor_speed_feature; docs/pinn.md "Why the learned models stalled").
name: d1
description: aggressive stick flight to 12 m/s and 45 deg tilt, drag, motor lag, Dryden turbulence and gusts
scenario: ../scenarios/pinn-d1-nonlinear.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: false
rotor_speed_feature: true
generator:
  type: stick
  seed: 111
  duration_s: 760
  box_min_ned_m: [-60, -60, -15]
  box_max_ned_m: [60, 60, -3]
  min_altitude_m: 3.0
  max_speed_mps: 12             # PX4 MPC_XY_VEL_MAX default
  max_climb_mps: 3.0
  max_descent_mps: 1.5
  max_acceleration_mps2: 9.81   # g tan 45 deg: PX4 MPC_TILTMAX_AIR default 45 deg
  max_vertical_acceleration_mps2: 4.0
  max_jerk_mps3: 30
  velocity_gain_per_s: 1.8
  max_yaw_rate_radps: 2.0
  max_yaw_acceleration_radps2: 6.0
  hold_min_s: 0.5
  hold_max_s: 3.0
  release_probability: 0.15
  min_speed_fraction: 0.3
  yaw_probability: 0.4
