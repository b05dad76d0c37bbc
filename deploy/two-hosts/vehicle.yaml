# The learner on another host, vehicle side: plant, disturbance, the ESN controller and the
# logger on this machine; the ESN learner runs on a second machine started with
# deploy/two-hosts/learner.yaml (same domain, scenario and seed). Lockstep with the
# synchronous learner mode, so the run equals `trustfly sim configs/scenarios/thesis-5.6.3.yaml
# --controller esn` bit for bit, as on one host.
#   host A:  TRUSTFLY_DDS_INTERFACE=eth0 trustfly up deploy/two-hosts/learner.yaml
#   host B:  TRUSTFLY_DDS_INTERFACE=eth0 trustfly up deploy/two-hosts/vehicle.yaml
# The learner's weight snapshots are a foreign role here: the launcher starts nothing until
# it has discovered their writer on the other host (foreign_timeout_s), so the order in
# which the two hosts are started does not matter within that time.
# Manifest keys: deploy/README.md; the DDS set-up: deploy/two-hosts/cyclonedds.xml.
description: Table 5.2 scenario A, vehicle host (plant, disturbance, ESN controller, logger); learner on another host
domain: 48
mode: lockstep
scenario: ../../configs/scenarios/thesis-5.6.3.yaml
cyclonedds_config: cyclonedds.xml
peer_timeout_s: 120
foreign_roles: [trustfly/learner/esn_weights]
foreign_timeout_s: 120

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
  logger:
    executable: trustfly-logger
    cpu: [1]
    args: [--controller, esn]
