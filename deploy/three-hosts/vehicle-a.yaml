# A fleet over three hosts, vehicle host A: vehicle 1's plant, disturbance and ESN
# controller (synchronous learner mode, lockstep). Its learner runs on the learners' host
# (learners.yaml), vehicle 2 on host B (vehicle-b.yaml), the fleet's logger wherever
# ground.yaml is started; all four on one domain, scenario and per-vehicle seeds and
# offsets, so each vehicle's run equals vehicles 1 and 2 of `trustfly sim --fleet
# deploy/fleet.yaml` bit for bit (docs/fleets.md, "Across hosts and faults").
#   learners' host:  TRUSTFLY_DDS_INTERFACE=eth0 trustfly up deploy/three-hosts/learners.yaml
#   host A:          TRUSTFLY_DDS_INTERFACE=eth0 trustfly up deploy/three-hosts/vehicle-a.yaml
#   host B:          TRUSTFLY_DDS_INTERFACE=eth0 trustfly up deploy/three-hosts/vehicle-b.yaml
#   any host:        TRUSTFLY_DDS_INTERFACE=eth0 trustfly up deploy/three-hosts/ground.yaml
# The learners' snapshots are a foreign role here: nothing starts before their writer is
# discovered (foreign_timeout_s), so the hosts may be started in any order within that time.
# Manifest keys: deploy/README.md; the DDS set-up: deploy/two-hosts/cyclonedds.xml.
description: Fleet over three hosts, host A (vehicle 1 - plant, disturbance, ESN controller); learners on another host
domain: 61
mode: lockstep
scenario: ../../configs/scenarios/thesis-5.6.3.yaml
cyclonedds_config: ../two-hosts/cyclonedds.xml
peer_timeout_s: 120
foreign_roles: [trustfly/learner/esn_weights]
foreign_timeout_s: 120

vehicles:
  - id: 1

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
    after: [disturbance]   # the controller is READY only once it hears the plant
