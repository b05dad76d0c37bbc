# A fleet over three hosts, the learners' host: one ESN learner (Algorithm 2) per vehicle
# of hosts A and B, each on its own vehicle's scenario (ids, seeds and offsets as in
# vehicle-a.yaml and vehicle-b.yaml); the layout and how to start it: vehicle-a.yaml.
# The run ends here when every learner has seen its vehicle's last step (each exits 0).
description: Fleet over three hosts, learners' host (the ESN learners of vehicles 1 and 2)
domain: 61
mode: lockstep
scenario: ../../configs/scenarios/thesis-5.6.3.yaml
cyclonedds_config: ../two-hosts/cyclonedds.xml
peer_timeout_s: 120

vehicles:
  - id: 1
  - id: 2
    offset_ned_m: [0, 5, 0]
    seed: 2

services:
  learner:
    executable: trustfly-learner
    cpu: [1]
    # Ready once its heartbeat is seen; it waits (peer_timeout_s) for its vehicle's states.
    restart: {policy: on-failure, backoff_s: 0.5, max_restarts: 3}
