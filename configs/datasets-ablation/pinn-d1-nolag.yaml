# Ablation (docs/pinn.md): configs/scenarios/pinn-d1.yaml with an instantaneous motor
# (airsim-quad-nolag.yaml beside this file). The trajectory is replaced by trustfly dataset.
name: pinn-d1-nolag
vehicle: airsim-quad-nolag.yaml
seed: 31
duration_s: 10
control_period_s: 0.01         # 100 Hz control; samples are taken every 0.05 s
physics_step_s: 0.001
sensors: none
trajectory:
  - {type: hover, position_ned_m: [0, 0, -5]}
controllers:
  default: nominal
  nominal:
    position_bandwidth_radps: 2.5
    attitude_bandwidth_radps: 15
