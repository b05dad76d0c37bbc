# Thesis 4.6.2, maneuver #1: a 360 degree flip of the Ch. 4 Parrot mini-drone.
# Keys: docs/scenarios.md.
name: thesis-4.6.2-flip
description: >
  Hover at p = [0, 0, -6] m (NED), at 15 s follow R_d(t) = exp(4 pi t hat(e_y)) (one
  full turn about body y in 0.5 s) in attitude-only mode with the position loop off,
  hold R_d = I for 0.1 s, then return to position hold at the same point.
vehicle: parrot-mini          # m 0.063 kg, J 1e-4 diag(0.5829, 0.7169, 1), g 9.8, rotor lag on
seed: 1
seeds: 1
duration_s: 25
control_period_s: 0.002       # 500 Hz control
physics_step_s: 0.001         # 1 kHz physics
# Choice: the thesis hovers at (0, 0, 4) before and (0, 0, -2) after, which cannot both
# be altitudes in NED (and the drone is not asked to move between them). We hover at
# 6 m altitude before and after. During the flip the thrust vector turns through a full
# circle, so its mean vertical component is zero: the drone falls freely on average
# (1.2 m and 4.9 m/s down after 0.5 s), and stopping that takes another ~2 m: the
# lowest point is ~3.4 m below the hover point, so 4 m would leave 0.6 m to the ground.
initial_state:
  position_ned_m: [0, 0, -6]  # starts in hover (rotors at hover speed), no take-off
sensors: none                 # "no uncertainties are considered for this maneuver" (4.6.2)
trajectory:
  - {type: hover, position_ned_m: [0, 0, -6]}
  - type: flip
    start_s: 15
    axis_body: [0, 1, 0]      # phi_d = e_y
    rotation_rate_radps: 12.566370614359172   # 4 pi
    turns: 1                  # 0.5 s; thrust: the controller's hover thrust m_bar g
    position_ned_m: [0, 0, -6]  # only reported (metrics), the position loop is off
  # Choice: the flip ends with the vehicle still turning at 4 pi rad/s (w_d steps to 0)
  # and falling at 4.9 m/s. Re-engaging the position loop at once demands near-maximum
  # thrust, and with thrust-first allocation that leaves too little differential thrust
  # to stop the rotation: the drone turned a second, uncontrolled time and hit the
  # ground. Between 15.5 s and 15.6 s the flip piece (sampled past its end) holds
  # R_d = I, w_d = 0 at hover thrust, which stops the rotation within ~0.05 s; then
  # the hover piece re-engages the backstepping position loop.
  - {type: hover, start_s: 15.6, position_ned_m: [0, 0, -6]}
controllers:
  default: adaptive
  # Gains (adaptive and logmap share them; logmap = adaptive with both laws off):
  # attitude K_r = w_n^2 J, K_w = 2 (0.9) w_n J with w_n = 40 rad/s, fast enough to
  # follow the 4 pi rad/s turn (the 20/30 ms rotor lag limits it); position
  # K_p = K_v = 3 1/s. c is half of the (4.19) bound (for_vehicle); the loader checks
  # (4.19). Bounds as the helix scenario (m in [0.04, 0.12] kg, J up to the 4.6.3 values)
  # although nothing changes here. The controllers' thrust limit must stay below the
  # rotors' maximum (~90 %) so that differential thrust remains while the position loop
  # saturates the collective after the flip.
  adaptive:
    mass_bounds_kg: [0.04, 0.12]
    inertia_max_diag_kgm2: [0.0030, 0.0037, 0.0051]
    attitude_bandwidth_radps: 40
    position_gain_per_s: 3
  nominal:
    position_bandwidth_radps: 2.0
    attitude_bandwidth_radps: 40
