# An offboard program flies the vehicle: trustfly/reference/setpoint is written by a
# participant this launcher does not start (a ground station, a planner on another
# host). `trustfly up` waits until a writer of it is discovered on the domain (at most
# foreign_timeout_s), then starts the set; the controller follows the newest setpoint
# instead of the scenario's trajectory, and the result says an external reference was
# active (the tracking errors are still against the scenario's trajectory).
# The viewer shows the flight on ws://127.0.0.1:8766 and http://127.0.0.1:8766/
# (docs/viewer.md). The offboard publisher can itself be a viewer client: started
# first, `trustfly view --domain 49 --allow-publish` is the writer this set waits for,
# and Foxglove's Publish panel sends the setpoints. Manifest keys: deploy/README.md.
#   trustfly up deploy/foreign-reference.yaml      # then start the setpoint publisher
description: hover.yaml in real time, reference from an offboard publisher
domain: 49
mode: realtime
scenario: ../configs/scenarios/hover.yaml
foreign_roles: [trustfly/reference/setpoint]
foreign_timeout_s: 60

services:
  controller: {executable: trustfly-controller, cpu: [1]}
  disturbance: {executable: trustfly-disturbance, cpu: [0]}
  plant:
    executable: trustfly-plant
    cpu: [0]
    after: [disturbance, viewer]   # the controller is READY only once it hears the plant
  viewer: {executable: trustfly-viewer, cpu: [1], args: [--port, "8766"]}
