# Thesis 4.6.2, maneuver #1: a 360 degree flip of the Ch. 4 Parrot mini-drone (adaptive controller).
# The scenario file sets the vehicle, controller, gains and rates; the three services fly
# it in lockstep over DDS on loopback. Manifest keys: deploy/README.md.
#   trustfly up deploy/thesis-4.6.2-flip.yaml
description: Thesis 4.6.2, maneuver #1: a 360 degree flip of the Ch. 4 Parrot mini-drone (adaptive controller)
domain: 42
mode: lockstep
scenario: ../configs/scenarios/thesis-4.6.2-flip.yaml

services:
  controller: {executable: trustfly-controller, cpu: [0]}
  disturbance: {executable: trustfly-disturbance, cpu: [0]}
  plant:
    executable: trustfly-plant
    cpu: [0]
    after: [disturbance]   # the controller is READY only once it hears the plant
