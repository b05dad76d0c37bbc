# Table 5.2 scenario B (thesis 5.6.4) flown on what a real vehicle measures: the same
# vehicle, wind force, trajectory and controllers as thesis-5.6.4.yaml, with the
# controllers and the ESN on the onboard error-state Kalman filter (ICM-42688-class IMU,
# RTK GNSS, barometer, magnetometer). The `fnn` model of scripts/table-5.2b was trained
# on a true-state flight. Keys: docs/scenarios.md, docs/estimation.md.
name: thesis-5.6.4-sensors
description: >
  Figure-8 p_d(t) = [cos(0.5 t), sin(t), -5] m for 50 s from p(0) = [0, 0, -5] m at rest,
  with f_a = [g(35, 3, 10) + g(20, 5, 5), g(20, 10, 5) + g(30, 35, 4), 0] N (NED),
  g(a, mu, sigma) = a exp(-(t - mu)^2 / (2 sigma^2)); no torque disturbance.
vehicle: thesis-ch5
seed: 1
seeds: 20                      # the thesis averages its ESN results over 20 seeds
duration_s: 50
control_period_s: 0.02         # Ts of the thesis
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
  # (5.16): f_x as printed. The y entry is illegible in the thesis; our choice
  # (libs/disturbance/README.md, "Scenario B y component"): a 20 N pulse at 10 s inside
  # the training span and a 30 N pulse at 35 s, so that 31-39 s is the only part of the
  # test period whose force (and the attitude that holds it) leaves the range seen in
  # 0-28 s, the out-of-distribution window of Fig. 5.6.
  - name: wind_force
    type: gaussian_force
    pulses_ned:
      x:
        - {amplitude_N: 35, mean_s: 3, sigma_s: 10}
        - {amplitude_N: 20, mean_s: 5, sigma_s: 5}
      y:
        - {amplitude_N: 20, mean_s: 10, sigma_s: 5}
        - {amplitude_N: 30, mean_s: 35, sigma_s: 4}
trajectory:
  - type: figure8_ch5
controllers:
  default: nominal
  nominal:
    preset: thesis_ch5         # scenario A's gains: one nominal law for Table 5.2
    # w_ref (5.8d) is the angular velocity of R_ref, and R_ref follows -f_u, which holds
    # -f_a_hat (5.10, and the text after (5.12b)); so the rate of the compensation is fed
    # forward too (filtered over 0.05 s; NominalGeometricParams). This wind changes by
    # up to 4.5 N/s in the test period: without it the 10 rad/s attitude loop lags the
    # tilt by ~0.02 rad (0.7 N of thrust in the wrong direction), which was most of the
    # ESN's test-period y and z error (0.035 / 0.015 m -> 0.006 / 0.001 m). Scenario A's
    # force is constant, so the option would change little there; it is not set there.
    compensation_rate_filter_s: 0.05
  # The 5.6.3 learner settings (see thesis-5.6.3.yaml for the two documented deviations
  # about when learning starts), with a force envelope that holds this wind: up to
  # 54.5 N north (t = 4.4 s) and 30 N east, about 1.9 m g; the envelope is 2.2 m g.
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
    limits:
      max_weight_norm: 1.0e4
      max_staleness_steps: 5
      force_envelope_N: 64.0
      torque_envelope_Nm: 5.8
  # The offline baseline: 5 x 20 cascade-forward network trained by Levenberg-Marquardt
  # (trustfly model train --kind fnn); its model file comes from `--model FILE` (the
  # reproduction script trains it). Clipped by the same envelope as the ESN.
  fnn: {}
report_spans:                  # Fig. 5.6: the FNN's training span and its test spans
  - {from_s: 0, to_s: 28, label: "FNN training span"}
  - {from_s: 28, to_s: 31, label: "test, in-distribution"}
  - {from_s: 31, to_s: 39, label: "test, out-of-distribution"}
  - {from_s: 39, to_s: 50, label: "test, in-distribution"}
  - {from_s: 28, to_s: 50, label: "whole test period"}
# The thesis's Table 5.2 B. `trustfly sim` prints them beside the whole-flight MAE; the
# like-for-like comparison is the "28-50 s whole test period" row of the span table
# (scripts/table-5.2b prints it beside these): from the 5.6.3 start (level, at rest, 1 m
# off the figure-8) under 45.6 N of wind at t = 0 the thesis's x value is not reachable
# over the whole flight (docs/scenarios.md, "How we read 5.6.4").
published_results:
  - {controller: fnn, mae_m: [0.0905, 0.0842, 0.0060], source: "thesis Table 5.2, scenario B (FNN, true state)"}
  - {controller: esn, mae_m: [0.0036, 0.0167, 0.0028], source: "thesis Table 5.2, scenario B (true state), mean of 20 seeds"}
