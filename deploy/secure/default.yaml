# deploy/default.yaml in an authenticated, access-controlled, encrypted DDS domain: every
# service starts with its own certificate and signed permissions from `security:`, which
# the first command below makes (docs/security.md). The run equals the unsecured one bit
# for bit.
#   trustfly security init deploy/secure/pki --manifest deploy/secure/default.yaml
#   trustfly up deploy/secure/default.yaml
#
# The main job: Table 5.2 scenario A of the thesis (5.6.3: figure-8 under a constant
# force and sinusoidal torques) flown with the online-learning ESN controller (Ch. 5):
# plant, disturbance and controller on core 0, the ESN learner (trustfly-learner) on
# core 1, over DDS on loopback, in lockstep with the synchronous learner mode, so the run
# is bit-identical to `trustfly sim configs/scenarios/thesis-5.6.3.yaml --controller esn`.
# Manifest keys: deploy/README.md.
description: Table 5.2 scenario A (secured domain), ESN controller with its learner on core 1, lockstep over DDS
domain: 52
mode: lockstep
scenario: ../../configs/scenarios/thesis-5.6.3.yaml
# Made by `trustfly security init`; relative to this file. Not in git: each user makes
# their own keys.
security: pki
# cyclonedds_config: unset -> the built-in loopback-only configuration

services:
  controller:
    executable: trustfly-controller
    # sync: before command k, wait for the learner's snapshot trained through k-1 (the
    # embedded run's order). async (the real-time default) applies the newest one.
    args: [--controller, esn, --learner, sync]
    cpu: [0]
  disturbance:
    executable: trustfly-disturbance
    cpu: [0]
  plant:
    executable: trustfly-plant
    cpu: [0]
    # The plant owns simulation time and its end is the end of the run. It starts once
    # the disturbance service listens and the logger records; not after the
    # controller's readiness, because the controller becomes READY only once it hears
    # the plant (the plant waits for the controller's command writer itself, up to the
    # scenario's peer timeout).
    after: [disturbance, logger]
  learner:
    executable: trustfly-learner
    cpu: [1]
    # A learner that dies is restarted; meanwhile the controller flies its base law
    # (nominal) and re-adopts the new run's snapshots once they are valid again.
    restart: {policy: on-failure, backoff_s: 0.5, max_restarts: 3}
  # Every run is recorded: <run dir>/run.mcap (runs/<UTC time>/ unless `trustfly up
  # --run-dir`), every topic as raw CDR with the scenario as metadata, for `trustfly log`,
  # `trustfly report`, `trustfly replay` and Foxglove. It stops after the plant finishes.
  logger:
    executable: trustfly-logger
    cpu: [1]
    args: [--controller, esn]   # recorded in the metadata with the scenario
