# D2: near-ground flight with drag and the Conyers ground effect, ~6k samples at 0.05 s.
# Altitudes 0.2-1.2 m (z/R = 1.7-10.5 for R = 0.1143 m: the range where the Conyers
# model departs from out-of-ground-effect thrust). Altitude is an extra input feature.
name: d2
description: near-ground flight, drag, Conyers ground effect
scenario: ../scenarios/pinn-d2.yaml
controller: nominal
sample_period_s: 0.05
settle_s: 2.0
altitude_feature: true
generator:
  seed: 202
  duration_s: 305
  box_min_ned_m: [-15, -15, -1.2]
  box_max_ned_m: [15, 15, -0.2]
  max_speed_mps: 3
  max_acceleration_mps2: 4
  min_leg_m: 1
  max_leg_m: 6
  min_speed_fraction: 0.3
  max_yaw_step_rad: 1.5
  waypoints_per_chunk: 8
  pause_max_s: 1.0
  box_margin_m: 0.3       # redraw chunks whose reference overshoots the box by more
  min_altitude_m: 0.15     # ... or comes closer to the ground
