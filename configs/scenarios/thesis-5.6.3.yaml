# Table 5.2 scenario A (thesis 5.6.3): figure-8 under a constant force and sinusoidal
# torques, the vehicle of Ch. 5. Keys: docs/scenarios.md.
name: thesis-5.6.3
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
sensors: none                  # the thesis's Ch. 5 simulation feeds the true state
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
    preset: thesis_ch5         # K_p 10 N/m, K_v 10.9 N s/m, K_r 50 N m/rad, K_w 9 N m s/rad
published_results:
  - {controller: nominal, mae_m: [0.4951, 0.2969, 0.0342], source: "thesis Table 5.2, scenario A"}
  - {controller: esn, mae_m: [0.0387, 0.0277, 0.0096], source: "thesis Table 5.2, scenario A, mean of 20 seeds"}
