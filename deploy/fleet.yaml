# A fleet of three vehicles on one DDS domain (issue 18, docs/fleets.md): Table 5.2
# scenario A per vehicle, each vehicle its own plant, disturbance, controller and learner
# (one learner per vehicle: docs/fleets.md says why), one logger for the fleet. Every
# service reads only its own vehicle's samples (DDS topic filters on the vehicle_id key).
#   trustfly up deploy/fleet.yaml
#   trustfly sim --fleet deploy/fleet.yaml     # the same fleet in one process, same numbers
# Manifest keys: deploy/README.md.
description: Three vehicles flying Table 5.2 scenario A side by side, lockstep over DDS
domain: 53
mode: lockstep
scenario: ../configs/scenarios/thesis-5.6.3.yaml

# A count (`vehicles: 3`: ids 1..3, each vehicle_spacing_ned_m from the previous, default
# 5 m east) or a list with per-vehicle overrides: seed, offset_ned_m (the whole flight
# moved: start and trajectory), controller, cpu (per service of the set below).
vehicles:
  - id: 1
  - id: 2
    offset_ned_m: [0, 5, 0]
    seed: 2
  - id: 3
    offset_ned_m: [0, 10, 0]
    seed: 3
    cpu: {controller: [1]}     # e.g. `controller: adaptive+esn` would fly another law
near_miss_radius_m: 1.0   # any two vehicles closer than this at some step: a near-miss

# One vehicle's set; `trustfly up` starts it once per vehicle (names <service>-v<id>).
services:
  controller:
    executable: trustfly-controller
    args: [--controller, esn, --learner, sync]
    cpu: [0]
  disturbance:
    executable: trustfly-disturbance
    cpu: [0]
  plant:
    executable: trustfly-plant
    cpu: [0]
    after: [disturbance, logger]
  learner:
    executable: trustfly-learner
    cpu: [1]
  # Serves the fleet (started once): every vehicle's topics into one run.mcap; it stops
  # after every vehicle's plant has finished.
  logger:
    executable: trustfly-logger
    cpu: [1]
    args: [--controller, esn]
