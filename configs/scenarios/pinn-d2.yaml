# Thesis Ch. 3 data set D2: near-ground flight with drag and the Conyers ground effect
# (Appendix A.2, [78]). Trajectory and duration are replaced by `trustfly dataset`.
name: pinn-d2
vehicle: airsim-quad
seed: 32
duration_s: 10
control_period_s: 0.01
physics_step_s: 0.001
sensors: none
ground_effect:
  model: conyers
trajectory:
  - {type: hover, position_ned_m: [0, 0, -0.5]}
controllers:
  default: nominal
  nominal:
    position_bandwidth_radps: 2.5
    attitude_bandwidth_radps: 15
