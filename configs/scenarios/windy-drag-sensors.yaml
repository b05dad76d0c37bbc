# A windy day that acts through drag (not as a lumped force): the AirSim-class quad of
# Ch. 3 (rotor and body drag, configs/vehicles/airsim-quad.yaml) flies the Ch. 5
# figure-8 in a wind blowing from the south-west at 6 m/s that swells by 3 m/s every
# 20 s, on the onboard error-state Kalman filter (ICM-42688-class IMU, RTK GNSS,
# barometer, magnetometer). Keys: docs/scenarios.md, docs/estimation.md.
name: windy-drag-sensors
description: >
  Figure-8 p_d(t) = [cos(0.5 t), sin(t), -5] m for 30 s from p(0) = [0, 0, -5] m at rest,
  in a wind of 6 + 3 sin(2 pi 0.05 t) m/s along [1, 0.5, 0] (NED, normalised); the force
  is the vehicle's drag of its air-relative velocity, so it changes with the vehicle's
  own motion along the figure-8.
vehicle: airsim-quad
seed: 1
seeds: 10
duration_s: 30
control_period_s: 0.01         # 100 Hz control, 10 IMU samples per period
physics_step_s: 0.001
initial_state:
  position_ned_m: [0, 0, -5]
sensors: none
sensor_suite:
  imu: icm42688
  position: rtk_gnss
  barometer: bmp388
  yaw: magnetometer
state_source: estimated
disturbances:
  - name: wind
    type: periodic_wind
    direction_ned: [1, 0.5, 0]
    mean_speed_mps: 6
    amplitude_mps: 3
    frequency_hz: 0.05
trajectory:
  - type: figure8_ch5
controllers:
  default: nominal
  nominal:
    position_bandwidth_radps: 2.5
    attitude_bandwidth_radps: 15
  esn:
    label_source: specific_force   # docs/estimation.md, "Labels"
    reservoir:
      washout_steps: 2
      #            p_z  v_n v_e v_d roll pitch yaw w_x w_y w_z
      input_offset: [-5, 0,  0,  0,  0,   0,    0,  0,  0,  0]
      input_scale:  [1,  1,  1,  1,  3,   3,    3,  1,  1,  1]
    readout:
      window_samples: 20
      ridge_lambda: 0.1
      min_train_samples: 2
