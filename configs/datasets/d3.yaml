# D3: agile flight with drag and the periodic wind of Fig. 3.6, ~5k samples at 0.05 s.
name: d3
description: agile pilot-like flight, drag, periodic wind 2.5 sin(pi t/5) + 2.5 m/s
scenario: ../scenarios/pinn-d3.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: false
generator:
  seed: 303
  duration_s: 255
  box_min_ned_m: [-40, -40, -12]
  box_max_ned_m: [40, 40, -3]
  max_speed_mps: 8
  max_acceleration_mps2: 9
  min_leg_m: 2
  max_leg_m: 15
  min_speed_fraction: 0.3
  max_yaw_step_rad: 1.5
  waypoints_per_chunk: 10
  pause_max_s: 1.0
  box_margin_m: 2.0       # redraw chunks whose reference overshoots the box by more
  min_altitude_m: 1.5     # ... or comes closer to the ground
