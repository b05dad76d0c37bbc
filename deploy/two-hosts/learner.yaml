# The learner on another host, learner side: the ESN learner (Algorithm 2) alone, on a
# machine other than the real-time controller's (start deploy/two-hosts/vehicle.yaml on
# that one, same domain, scenario and seed). It learns from the states and commands
# that cross the network and sends its weight snapshots back; the run ends here when the
# learner has seen the last step (it exits 0) or on SIGINT/SIGTERM.
#   TRUSTFLY_DDS_INTERFACE=eth0 trustfly up deploy/two-hosts/learner.yaml
# Manifest keys: deploy/README.md; the DDS set-up: deploy/two-hosts/cyclonedds.xml.
description: Table 5.2 scenario A, learner host (the ESN learner alone); vehicle on another host
domain: 48
mode: lockstep
scenario: ../../configs/scenarios/thesis-5.6.3.yaml
cyclonedds_config: cyclonedds.xml
peer_timeout_s: 120

services:
  learner:
    executable: trustfly-learner
    cpu: [1]
    # Ready once its heartbeat is seen; it waits (peer_timeout_s) for the vehicle's states.
    restart: {policy: on-failure, backoff_s: 0.5, max_restarts: 3}
