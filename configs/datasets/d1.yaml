# D1 (thesis Sec. 3.4.2): agile manoeuvres "with maximum linear speed up to 8 m/s and
# drag force", ~15k samples at 0.05 s (760 s of flight), flown "through manual flight
# ... using a joystick or gamepad" with PX4 in the loop. Our pilot: a seeded stick
# generator in a PX4-style position mode (libs/dataset stick_trajectory.hpp; keys and
# the reasons for each value: docs/pinn.md).
name: d1
description: agile manual-style flight (stick pilot), drag, max 8 m/s
scenario: ../scenarios/pinn-d1.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: false
generator:
  type: stick
  seed: 101
  duration_s: 760
  box_min_ned_m: [-40, -40, -12]
  box_max_ned_m: [40, 40, -3]
  min_altitude_m: 3.0
  max_speed_mps: 8              # thesis: up to 8 m/s
  max_climb_mps: 3.0            # PX4 MPC_Z_VEL_MAX_UP default
  max_descent_mps: 1.0          # PX4 MPC_Z_VEL_MAX_DN default
  max_acceleration_mps2: 6.87   # g tan 35 deg: PX4's manual tilt limit MPC_MAN_TILT_MAX 35 deg
  max_vertical_acceleration_mps2: 4.0
  max_jerk_mps3: 30             # tilt limit reached in ~0.23 s (sticks are not smoothed)
  velocity_gain_per_s: 1.8      # PX4 MPC_XY_VEL_P_ACC default, (m/s^2)/(m/s)
  max_yaw_rate_radps: 1.5
  max_yaw_acceleration_radps2: 4.0
  hold_min_s: 0.5
  hold_max_s: 4.0
  release_probability: 0.15
  min_speed_fraction: 0.2
  yaw_probability: 0.4
