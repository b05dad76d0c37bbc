# Thesis Ch. 3 data set D1 (Sec. 3.4.2): agile flight of the Table 3.1 AirSim quadrotor
# with drag (the vehicle file's rotor and body drag). The trajectory below is a
# placeholder: `trustfly dataset configs/datasets/d1.yaml` replaces it (and the duration)
# with the seeded pilot-like generator.
name: pinn-d1
vehicle: airsim-quad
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
