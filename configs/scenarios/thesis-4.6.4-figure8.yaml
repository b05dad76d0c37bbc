# Thesis 4.6.4, maneuver #3: a fast figure-8 of the Ch. 4 Parrot mini-drone with the
# thesis IMU (biases, noise) and rotor dynamics. Keys: docs/scenarios.md.
name: thesis-4.6.4-figure8
description: >
  Hover at the start point [8, 0, -4] m, then from 10 s track [8 cos(0.35 t), 8 sin(0.7 t),
  -4] m, yaw 0 (t since 10 s). The reference starts at 5.6 m/s east (no blend, as in the
  thesis), so the drone overshoots (to 7.6 m/s; thesis > 9 m/s) and rolls steeply while
  catching up (up to ~100 deg with the adaptive law); then it tracks within centimetres.
vehicle: parrot-mini          # m 0.063 kg, J 1e-4 diag(0.5829, 0.7169, 1), g 9.8, rotor lag on
seed: 1
seeds: 5
duration_s: 50                # 40 s of figure-8: 2.2 periods of the x motion (18 s each)
control_period_s: 0.005       # 200 Hz, the Simulink Parrot model's controller rate
physics_step_s: 0.001         # 1 kHz physics
initial_state:
  position_ned_m: [8, 0, -4]
# Thesis footnote 3: accelerometer bias [0.09, -0.06, 0.337] m/s^2 and noise power
# 1e-3 [0.2183, 0.1864, 0.3725] (m/s^2)^2/Hz, gyro bias [-0.0095, -0.0075, 0.0015] rad/s.
# The controllers use the measured state (the gyro bias reaches the attitude loop; the
# accelerometer is not used by these laws).
sensors: thesis_ch4_imu
trajectory:
  - {type: hover, position_ned_m: [8, 0, -4]}
  - {type: figure8_ch4, start_s: 10}
controllers:
  default: adaptive
  # Gains (adaptive and logmap share them; logmap = adaptive with both laws off):
  # K_r = w_n^2 J, K_w = 2 (0.9) w_n J with w_n = 20 rad/s (200 Hz control and the
  # 20/30 ms rotor lag), K_p = K_v = 3 1/s; c = half of the (4.19) bound (the loader
  # checks it). Projection sets as the helix scenario (m in [0.04, 0.12] kg, J columns up
  # to 1.2 x [0.0030, 0.0037, 0.0051] kg m^2).
  adaptive:
    mass_bounds_kg: [0.04, 0.12]
    inertia_max_diag_kgm2: [0.0030, 0.0037, 0.0051]
    attitude_bandwidth_radps: 20
    position_gain_per_s: 3
