# Thesis Ch. 3 D2: near-ground flight with drag and the Conyers ground effect, plus light
# Dryden turbulence (a real flight near the floor is not in still air). Trajectory and
# duration are replaced by `trustfly dataset`.
name: pinn-d2-nonlinear
vehicle: airsim-quad
seed: 42
duration_s: 10
control_period_s: 0.01
physics_step_s: 0.001
sensors: none
ground_effect:
  model: conyers
disturbances:
  - name: turbulence
    type: dryden
    wind_speed_at_6m_mps: 3      # light, as in configs/scenarios/hover.yaml
trajectory:
  - {type: hover, position_ned_m: [0, 0, -0.5]}
controllers:
  default: nominal
  nominal:
    position_bandwidth_radps: 2.5
    attitude_bandwidth_radps: 15
