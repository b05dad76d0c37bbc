# Real time at 500 Hz: take-off, hover and landing (configs/scenarios/hover.yaml, control
# period 2 ms) with the plant paced by the wall clock. Deadlines on the state and command
# streams guard the loop; a stalled plant sends the controller into its failsafe.
# The plant gets its own core and SCHED_FIFO when permitted (else a warning and the
# default policy). Manifest keys: deploy/README.md.
#   trustfly up deploy/realtime-500hz.yaml
description: hover.yaml in real time at 500 Hz
domain: 45
mode: realtime
scenario: ../configs/scenarios/hover.yaml

services:
  controller:
    executable: trustfly-controller
    cpu: [1]
    priority: {fifo: 40}
  disturbance:
    executable: trustfly-disturbance
    cpu: [0]
  plant:
    executable: trustfly-plant
    cpu: [0]
    priority: {fifo: 50}
    after: [disturbance]   # the controller is READY only once it hears the plant
