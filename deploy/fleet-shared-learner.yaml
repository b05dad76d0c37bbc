# deploy/fleet.yaml with ONE learner process serving the three vehicles (`learners:
# shared`, docs/fleets.md): each vehicle keeps its own ESN (reservoir, window, readout),
# its own snapshot stream and its own heartbeat "learner" that its controller adopts;
# the process serves them one after the other. Lockstep: every vehicle flies bit for bit
# its `trustfly sim --fleet` run. If that process dies, all three controllers fall back to
# their base law (deploy/fleet.yaml's learner per vehicle confines that to one).
#   trustfly up deploy/fleet-shared-learner.yaml
#   trustfly sim --fleet deploy/fleet-shared-learner.yaml   # the same numbers
description: Three vehicles flying Table 5.2 scenario A, one learner process for all three
domain: 55
mode: lockstep
scenario: ../configs/scenarios/thesis-5.6.3.yaml
vehicles:
  - id: 1
  - id: 2
    offset_ned_m: [0, 5, 0]
    seed: 2
  - id: 3
    offset_ned_m: [0, 10, 0]
    seed: 3
near_miss_radius_m: 1.0
learners: shared           # per_vehicle (default): learner-v1, learner-v2, learner-v3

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
  learner:                 # started once: trustfly-learner --vehicles 1,2,3
    executable: trustfly-learner
    cpu: [1]
  logger:
    executable: trustfly-logger
    cpu: [1]
    args: [--controller, esn]
