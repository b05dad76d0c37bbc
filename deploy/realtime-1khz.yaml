# Real time at 1 kHz for a minute (configs/scenarios/realtime-1khz.yaml), every service on
# core 0 so that core 1 is free (bench/realtime/bench-realtime puts a CPU hog there to
# show the loop does not care). SCHED_FIFO where permitted (else a warning and the
# default policy). Manifest keys: deploy/README.md.
#   trustfly up deploy/realtime-1khz.yaml
description: 60 s hover in real time at 1 kHz, all services on core 0
domain: 46
mode: realtime
scenario: ../configs/scenarios/realtime-1khz.yaml

services:
  controller:
    executable: trustfly-controller
    cpu: [0]
    priority: {fifo: 40}
  disturbance:
    executable: trustfly-disturbance
    cpu: [0]
    priority: {fifo: 30}
  plant:
    executable: trustfly-plant
    cpu: [0]
    priority: {fifo: 50}
    after: [disturbance]   # the controller is READY only once it hears the plant
