# Take-off, hover and landing of the Table 3.1 AirSim quadrotor in a light Dryden
# turbulence, with the Conyers ground effect near the ground. A quick, readable demo.
name: hover
vehicle: airsim-quad
seed: 7
seeds: 1
duration_s: 16
control_period_s: 0.002        # 500 Hz control
physics_step_s: 0.001          # 1 kHz physics
initial_state:
  position_ned_m: [0, 0, 0]    # resting on the ground
sensors: none
disturbances:
  - name: turbulence
    type: dryden
    mean_wind_ned_mps: [1, 0, 0]
    wind_speed_at_6m_mps: 3      # light turbulence (MIL-F-8785C: W20 = 15 knots is light)
ground_effect:
  model: conyers
trajectory:
  - {type: takeoff, from_ned_m: [0, 0, 0], altitude_m: 2, duration_s: 4}
  - {type: hover, position_ned_m: [0, 0, -2], duration_s: 8}
  - {type: landing, from_ned_m: [0, 0, -2], duration_s: 4}
controllers:
  default: nominal
  nominal:
    position_bandwidth_radps: 2.0
    attitude_bandwidth_radps: 15
