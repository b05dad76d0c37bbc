# D1 (thesis Sec. 3.4.2): agile manual-style flight up to 8 m/s with drag, ~15k samples
# at 0.05 s (760 s of flight). Keys: docs/pinn.md.
name: d1
description: agile pilot-like flight, drag, max 8 m/s
scenario: ../scenarios/pinn-d1.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: false
generator:
  seed: 101
  duration_s: 760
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
