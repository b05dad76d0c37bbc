# Thesis 4.6.3, maneuver #2: an elliptical helix under jumps of the inertia and the mass.
# The scenario file sets the vehicle, controller, gains and rates; the three services fly
# it in lockstep over DDS on loopback. Manifest keys: deploy/README.md.
#   trustfly up deploy/thesis-4.6.3-helix.yaml
description: Thesis 4.6.3, maneuver #2: an elliptical helix under jumps of the inertia and the mass
domain: 43
mode: lockstep
scenario: ../configs/scenarios/thesis-4.6.3-helix.yaml

services:
  controller: {executable: trustfly-controller, cpu: [0]}
  disturbance: {executable: trustfly-disturbance, cpu: [0]}
  plant:
    executable: trustfly-plant
    cpu: [0]
    after: [disturbance]   # the controller is READY only once it hears the plant
