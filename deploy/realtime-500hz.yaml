# Real time at 500 Hz: take-off, hover and landing (configs/scenarios/hover.yaml, control
# period 2 ms) with the plant paced by the wall clock, flown by the ESN controller (its
# readout from the learner process, asynchronously: the newest valid snapshot) and
# recorded by the logger. Deadlines on the state and command streams guard the loop; a
# stalled plant sends the controller into its failsafe. bench/realtime/bench-memory runs
# this set for 10 minutes to show that no service's memory grows.
# Placement: the state -> command path (plant, controller) at SCHED_FIFO on core 0; the
# disturbance at SCHED_FIFO on core 1, where it preempts whatever else runs there and
# computes the wrench in parallel with the command; the learner and the logger, which
# are not on the step's critical path, at the default policy on core 1. SCHED_FIFO where
# permitted (else a warning and the default policy). Manifest keys: deploy/README.md.
# The viewer serves the flight live on ws://127.0.0.1:8765 (Foxglove: open a Foxglove
# WebSocket connection to it) and http://127.0.0.1:8765/ (the browser page); view only
# (add --allow-publish to its args to steer). docs/viewer.md.
#   trustfly up deploy/realtime-500hz.yaml
description: hover.yaml in real time at 500 Hz, ESN controller with its learner, recorded
domain: 45
mode: realtime
scenario: ../configs/scenarios/hover.yaml

services:
  controller:
    executable: trustfly-controller
    args: [--controller, esn]   # --learner async (the real-time default)
    cpu: [0]
    priority: {fifo: 40}
  disturbance:
    executable: trustfly-disturbance
    cpu: [1]
    priority: {fifo: 30}
  plant:
    executable: trustfly-plant
    args: [--busy-wait-us, "100"]   # sleep to 100 us before each tick, then spin
    cpu: [0]
    priority: {fifo: 50}
    after: [disturbance, logger, viewer]   # the controller is READY only once it hears the plant
  learner:
    executable: trustfly-learner
    cpu: [1]
    restart: {policy: on-failure, backoff_s: 0.5, max_restarts: 3}
  logger:
    executable: trustfly-logger
    cpu: [1]
    args: [--controller, esn]   # recorded in the metadata with the scenario
  viewer:
    executable: trustfly-viewer
    cpu: [1]
    args: [--port, "8765"]
