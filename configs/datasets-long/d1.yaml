# D1 with the rotor speeds (configs/datasets-ablation/d1-rotor.yaml), flown 4x as long: 3040 s,
# 60,760 samples. The learning curve vs data size (docs/pinn.md) says the learned models are
# data-limited on the 760 s flight; with 4x the flight the DNN reaches the thesis's |dy|.
name: d1
description: D1 stick flight with rotor speeds as features, 3040 s (4x the shipped D1)
scenario: ../scenarios/pinn-d1.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: false
rotor_speed_feature: true       # the ablation: the rotors' speeds as 4 extra features
generator:
  type: stick
  seed: 101
  duration_s: 3040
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
