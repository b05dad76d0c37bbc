# A minute of real-time flight at 1 kHz control (issue #6's real-time figure): take-off,
# 52 s hover and landing of the Table 3.1 AirSim quadrotor in light Dryden turbulence
# with the Conyers ground effect. Flown by deploy/realtime-1khz.yaml and
# bench/realtime/bench-realtime (which adds a CPU hog on the other core).
name: realtime-1khz
vehicle: airsim-quad
seed: 7
seeds: 1
duration_s: 60
control_period_s: 0.001        # 1 kHz control
physics_step_s: 0.0005         # 2 kHz physics
initial_state:
  position_ned_m: [0, 0, 0]    # resting on the ground
sensors: none
disturbances:
  - name: turbulence
    type: dryden
    mean_wind_ned_mps: [1, 0, 0]
    wind_speed_at_6m_mps: 3
ground_effect:
  model: conyers
trajectory:
  - {type: takeoff, from_ned_m: [0, 0, 0], altitude_m: 2, duration_s: 4}
  - {type: hover, position_ned_m: [0, 0, -2], duration_s: 52}
  - {type: landing, from_ned_m: [0, 0, -2], duration_s: 4}
controllers:
  default: nominal
  nominal:
    position_bandwidth_radps: 2.0
    attitude_bandwidth_radps: 15
