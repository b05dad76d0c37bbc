# Thesis 5.6.4, Table 5.2 scenario B: the 50 s figure-8 in the sum-of-Gaussians wind,
# flown with the online-learning ESN controller (Ch. 5); plant, disturbance and controller
# on core 0, the ESN learner on core 1, over DDS on loopback, lockstep with the
# synchronous learner mode (bit-identical to `trustfly sim configs/scenarios/thesis-5.6.4.yaml
# --controller esn`). The offline FNN baseline of the same table: scripts/table-5.2b.
#   trustfly up deploy/thesis-5.6.4.yaml
# Manifest keys: deploy/README.md.
description: Table 5.2 scenario B, ESN controller with its learner on core 1, lockstep over DDS
domain: 47
mode: lockstep
scenario: ../configs/scenarios/thesis-5.6.4.yaml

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
    after: [disturbance, logger]   # the controller is READY only once it hears the plant
  learner:
    executable: trustfly-learner
    cpu: [1]
    restart: {policy: on-failure, backoff_s: 0.5, max_restarts: 3}
  logger:
    executable: trustfly-logger
    cpu: [1]
    args: [--controller, esn]
