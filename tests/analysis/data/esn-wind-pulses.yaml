# Test flight for `trustfly analyze`: the Table 5.2 A figure-8 and vehicle with the esn
# settings of configs/scenarios/thesis-5.6.3.yaml, under a lumped "wind" force made of
# Gaussian pulses (5.15)-(5.16) like scenario B, so the wind magnitude varies over the run.
name: esn-wind-pulses
vehicle: ../../../configs/vehicles/thesis-ch5.yaml
seed: 3
seeds: 4
duration_s: 50                 # like scenario B (5.6.4); tests shorten it
control_period_s: 0.02
physics_step_s: 0.001
initial_state:
  position_ned_m: [0, 0, -5]
sensors: none
disturbances:
  - name: wind
    type: gaussian_force
    pulses_ned:
      x:
        - {amplitude_N: 10, mean_s: 6, sigma_s: 2}
        - {amplitude_N: 13, mean_s: 18, sigma_s: 3}
        - {amplitude_N: 5, mean_s: 30, sigma_s: 2}
        - {amplitude_N: 12, mean_s: 42, sigma_s: 3}
      y:
        - {amplitude_N: -5, mean_s: 24, sigma_s: 4}
  - name: torque
    type: sinusoidal_wrench
    torque_body_Nm:
      amplitude: [1, -1, 0]
      frequency_hz: [1, 1, 0]
trajectory:
  - type: figure8_ch5
controllers:
  default: esn
  nominal:
    preset: thesis_ch5
  esn:
    reservoir:
      washout_steps: 2
      input_offset: [-5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
      input_scale: [1, 1, 1, 1, 3, 3, 3, 1, 1, 1]
    readout:
      window_samples: 20
      ridge_lambda: 0.1
      min_train_samples: 2
    limits:
      force_envelope_N: 14.5
      torque_envelope_Nm: 5.8
