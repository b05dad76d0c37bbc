# Thesis 4.6.4, maneuver #3: a fast figure-8 with the thesis IMU and rotor dynamics.
# The scenario file sets the vehicle, controller, gains and rates; the three services fly
# it in lockstep over DDS on loopback. Manifest keys: deploy/README.md.
#   trustfly up deploy/thesis-4.6.4-figure8.yaml
description: Thesis 4.6.4, maneuver #3: a fast figure-8 with the thesis IMU and rotor dynamics
domain: 44
mode: lockstep
scenario: ../configs/scenarios/thesis-4.6.4-figure8.yaml

services:
  controller: {executable: trustfly-controller, cpu: [0]}
  disturbance: {executable: trustfly-disturbance, cpu: [0]}
  plant:
    executable: trustfly-plant
    cpu: [0]
    after: [disturbance]   # the controller is READY only once it hears the plant
