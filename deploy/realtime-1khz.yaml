# Real time at 1 kHz for a minute (configs/scenarios/realtime-1khz.yaml), every service on
# core 0 so that core 1 is free (bench/realtime/bench-realtime puts a CPU hog there to
# show the loop does not care). SCHED_FIFO where permitted (else a warning and the
# default policy). Manifest keys: deploy/README.md; what was measured: docs/realtime.md.
#   trustfly up deploy/realtime-1khz.yaml
# Why all on core 0: the step is a chain (state -> command and wrench -> plant) of about
# 100 us; on one core its wake-ups are local, while a wake-up across cores costs more
# than the step (on a virtual machine it is an exit to the host): the disturbance on
# core 1 gave a longer loop and no fewer misses (docs/realtime.md). The plant outranks
# its peers: it publishes the state, then sleeps in its waitset while they answer.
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
    # Sleep until 100 us before each tick, then spin: the kernel's wake-up latency
    # (cyclictest in bench/realtime/bench-realtime) lands before the tick instead of
    # after it (10 % of core 0 at 1 kHz).
    args: [--busy-wait-us, "100"]
    cpu: [0]
    priority: {fifo: 50}
    after: [disturbance]   # the controller is READY only once it hears the plant
  # The live view (docs/viewer.md) on core 1, away from the loop: ws://127.0.0.1:8767 and
  # http://127.0.0.1:8767/. bench/viewer measures what it and its clients cost the loop.
  viewer:
    executable: trustfly-viewer
    cpu: [1]
    args: [--port, "8767"]
