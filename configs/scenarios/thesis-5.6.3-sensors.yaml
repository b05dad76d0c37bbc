# Table 5.2 scenario A (thesis 5.6.3) flown on what a real vehicle measures: the same
# vehicle, disturbance, trajectory and controllers as thesis-5.6.3.yaml, but the
# controllers and the ESN get the onboard error-state Kalman filter's estimate, fused
# from an ICM-42688-class IMU at 1 kHz, RTK GNSS (1-2 cm, 10 Hz, 50 ms late), a
# barometer and a magnetometer heading. Keys: docs/scenarios.md, docs/estimation.md.
name: thesis-5.6.3-sensors
description: >
  Figure-8 p_d(t) = [cos(0.5 t), sin(t), -5] m for 20 s from p(0) = [0, 0, -5] m at rest,
  with f_a = [5, 3, 0] N (NED) and tau_a = [2 sin(2 pi t), -2 sin(2 pi t), 0] N m (body).
vehicle: thesis-ch5
seed: 1
seeds: 20                      # the thesis averages its ESN results over 20 seeds
duration_s: 20
control_period_s: 0.02         # Ts of the thesis
physics_step_s: 0.001          # 1 kHz physics, 20 sub-steps per control period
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
  - name: force
    type: constant_wrench
    force_ned_N: [5, 3, 0]
  - name: torque
    type: sinusoidal_wrench
    torque_body_Nm:
      amplitude: [2, -2, 0]
      frequency_hz: [1, 1, 0]
trajectory:
  - type: figure8_ch5          # sampled from t = 0 (1 m initial error in x, as in the thesis)
controllers:
  default: nominal
  nominal:
    preset: thesis_ch5         # K_p 10.7 N/m, K_v 9.5 N s/m, K_r 50 N m/rad, K_w 9 N m s/rad
  # `esn` = this nominal law + online residual learning (5.10-5.12, Algorithm 2); keys in
  # libs/scenario/include/tf/scenario/esn_loader.hpp. Table 5.1 network (5 x 20 tanh
  # units, rho 0.9, U[-1,1] weights), N_b = 20, lambda = 0.1; each seed draws its own
  # reservoir. Two deviations, both about *when* learning starts:
  #   washout_steps 2 (Table 5.1: 5) and min_train_samples 2 (Algorithm 2: train once the
  #   buffer holds N_b = 20). With Table 5.1 + Algorithm 2 the first readout comes at
  #   sample 25 (0.5 s), and the nominal law's transient from the 1 m initial error plus
  #   the uncompensated [5, 3, 0] N has by then grown into a 1 m excursion: 20 seeds give
  #   MAE [0.079, 0.075, 0.032] m, close to the floor of a perfect compensation switched
  #   on at 0.5 s ([0.074, 0.072, 0.031] m). Switched on before ~0.1 s, the excursion does
  #   not develop (perfect compensation from 0.08 s: [0.043, 0.013, 0.013] m). Training on
  #   a partly filled window from sample 4 (0.08 s) gets there; the window still slides
  #   over N_b = 20 samples once full.
  # Input normalisation (open in the thesis): p_z centred on the flight altitude, attitude
  # angles (a few hundredths of a rad once compensated) scaled x3.
  esn:
    # The accelerometer's mean over T_s instead of the estimated velocity's difference
    # (docs/estimation.md, "Labels").
    label_source: specific_force
    reservoir:
      washout_steps: 2
      #            p_z  v_n v_e v_d roll pitch yaw w_x w_y w_z
      input_offset: [-5, 0,  0,  0,  0,   0,    0,  0,  0,  0]
      input_scale:  [1,  1,  1,  1,  3,   3,    3,  1,  1,  1]
    readout:
      window_samples: 20
      ridge_lambda: 0.1
      min_train_samples: 2
    limits:
      max_weight_norm: 1.0e4     # |W_out|_F; seen: ~1e1..1e2 in this scenario
      max_staleness_steps: 5     # 0.1 s; synchronous mode delivers age 1
      force_envelope_N: 14.5     # 0.5 m g per NED axis (the [5, 3, 0] N fits)
      torque_envelope_Nm: 5.8    # l m g per body axis (the 2 N m sinusoid fits)
published_results:
  - {controller: nominal, mae_m: [0.4951, 0.2969, 0.0342], source: "thesis Table 5.2, scenario A (true state)"}
  - {controller: esn, mae_m: [0.0387, 0.0277, 0.0096], source: "thesis Table 5.2, scenario A (true state), mean of 20 seeds"}
