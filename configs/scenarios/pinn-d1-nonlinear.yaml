# Thesis Ch. 3 D1 made as nonlinear as a real agile flight (issue 22): the Table 3.1
# AirSim quad with its rotor/body drag and 5 ms motor lag, in Dryden turbulence with a
# mean wind and step gusts. The trajectory is a placeholder: `trustfly dataset
# configs/datasets-nonlinear/d1.yaml` replaces it (and the duration) with the stick pilot.
name: pinn-d1-nonlinear
vehicle: airsim-quad
seed: 41
duration_s: 10
control_period_s: 0.01         # 100 Hz control; samples are taken every 0.05 s
physics_step_s: 0.001
sensors: none
disturbances:
  - name: turbulence
    type: dryden
    mean_wind_ned_mps: [2, 1, 0]
    wind_speed_at_6m_mps: 7.7    # MIL-F-8785C W20 = 15 knots: "light" turbulence
  # Gusts of 4-6 m/s (a gusty day), rising in 0.5-1 s, held 2-5 s, spread over the flight.
  - {name: gust1, type: step_gust, gust_ned_mps: [5, 0, 0], start_time_s: 60, ramp_time_s: 0.5, hold_time_s: 4}
  - {name: gust2, type: step_gust, gust_ned_mps: [0, -5, 0], start_time_s: 170, ramp_time_s: 1.0, hold_time_s: 3}
  - {name: gust3, type: step_gust, gust_ned_mps: [-4, 4, 0], start_time_s: 290, ramp_time_s: 0.5, hold_time_s: 5}
  - {name: gust4, type: step_gust, gust_ned_mps: [0, 0, 2], start_time_s: 400, ramp_time_s: 0.5, hold_time_s: 2}
  - {name: gust5, type: step_gust, gust_ned_mps: [6, 0, 0], start_time_s: 520, ramp_time_s: 0.5, hold_time_s: 3}
  - {name: gust6, type: step_gust, gust_ned_mps: [0, 5, 0], start_time_s: 650, ramp_time_s: 1.0, hold_time_s: 4}
trajectory:
  - {type: hover, position_ned_m: [0, 0, -5]}
controllers:
  default: nominal
  nominal:
    position_bandwidth_radps: 2.5
    attitude_bandwidth_radps: 15
