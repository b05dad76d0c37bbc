# A fleet over three hosts, the ground station: one logger recording every vehicle's
# topics into one run.mcap (run directory: --run-dir); it stops once the plants of both
# vehicles have finished. Start it before the vehicle hosts to record from the first
# step. The layout and how to start it: vehicle-a.yaml.
description: Fleet over three hosts, ground station (the fleet's logger)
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
  logger:
    executable: trustfly-logger
    args: [--controller, esn]
