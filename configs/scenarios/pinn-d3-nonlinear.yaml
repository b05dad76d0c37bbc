# Thesis Ch. 3 D3 (periodic wind of Fig. 3.6, v_wind = 2.5 sin(pi t / 5) + 2.5 m/s north)
# with Dryden turbulence on top, for the aggressive stick pilot of
# configs/datasets-nonlinear/d3.yaml. Trajectory and duration are replaced by `trustfly dataset`.
name: pinn-d3-nonlinear
vehicle: airsim-quad
seed: 43
duration_s: 10
control_period_s: 0.01
physics_step_s: 0.001
sensors: none
disturbances:
  - name: wind
    type: periodic_wind
    direction_ned: [1, 0, 0]
    mean_speed_mps: 2.5
    amplitude_mps: 2.5
    frequency_hz: 0.1
  - name: turbulence
    type: dryden
    wind_speed_at_6m_mps: 7.7    # MIL-F-8785C W20 = 15 knots: "light"
trajectory:
  - {type: hover, position_ned_m: [0, 0, -5]}
controllers:
  default: nominal
  nominal:
    position_bandwidth_radps: 2.5
    attitude_bandwidth_radps: 15
