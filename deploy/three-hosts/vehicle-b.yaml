# A fleet over three hosts, vehicle host B: vehicle 2's plant, disturbance and ESN
# controller; the rest of the layout and how to start it: vehicle-a.yaml. Vehicle 2 is
# deploy/fleet.yaml's: 5 m east of vehicle 1, seed 2 (learners.yaml lists it the same).
description: Fleet over three hosts, host B (vehicle 2 - plant, disturbance, ESN controller); learners on another host
domain: 61
mode: lockstep
scenario: ../../configs/scenarios/thesis-5.6.3.yaml
cyclonedds_config: ../two-hosts/cyclonedds.xml
peer_timeout_s: 120
foreign_roles: [trustfly/learner/esn_weights]
foreign_timeout_s: 120

vehicles:
  - id: 2
    offset_ned_m: [0, 5, 0]
    seed: 2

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
    cpu: [1]
    after: [disturbance]
