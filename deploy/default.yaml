# The main job: Table 5.2 scenario A of the thesis (5.6.3: figure-8 under a constant
# force and sinusoidal torques) flown by the plant, disturbance and controller services
# over DDS on loopback, in lockstep (bit-identical to `trustfly sim`).
#   trustfly up deploy/default.yaml
# Manifest keys: deploy/README.md.
description: Table 5.2 scenario A, nominal controller, lockstep over DDS
domain: 41
mode: lockstep
scenario: ../configs/scenarios/thesis-5.6.3.yaml
# cyclonedds_config: unset -> the built-in loopback-only configuration

services:
  controller:
    executable: trustfly-controller
    cpu: [0]
  disturbance:
    executable: trustfly-disturbance
    cpu: [0]
  plant:
    executable: trustfly-plant
    cpu: [0]
    # The plant owns simulation time and its end is the end of the run. It starts once
    # the disturbance service listens; not after the controller's readiness, because the
    # controller becomes READY only once it hears the plant (the plant waits for the
    # controller's command writer itself, up to the scenario's peer timeout).
    after: [disturbance]
  # The ESN learner (thesis Ch. 5) on core 1; it lands with the learner service
  # (trustfly-learner). Uncomment then (and fly the `esn` controller: args of the
  # controller entry).
  # learner:
  #   executable: trustfly-learner
  #   cpu: [1]
  #   restart: {policy: on-failure, backoff_s: 0.5, max_restarts: 3}
