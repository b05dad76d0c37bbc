# Table 5.2 scenario A on realistic sensors (thesis-5.6.3-sensors.yaml): the plant
# publishes its sensor samples (ICM-42688-class IMU, RTK GNSS 50 ms late, barometer,
# magnetometer) on trustfly/sensors/samples, trustfly-estimator fuses them with the
# error-state Kalman filter and publishes trustfly/state/estimated, and the ESN
# controller flies on that estimate, lockstep over DDS on loopback. Bit-identical to
#   trustfly sim configs/scenarios/thesis-5.6.3-sensors.yaml --controller esn
# (docs/estimation.md).
#   trustfly up deploy/estimated.yaml
# Manifest keys: deploy/README.md.
description: Table 5.2 A on the estimator (sensors in the plant, ESKF in its own service), ESN controller
domain: 54
mode: lockstep
scenario: ../configs/scenarios/thesis-5.6.3-sensors.yaml

services:
  controller:
    executable: trustfly-controller
    args: [--controller, esn, --learner, embedded]
    cpu: [1]
  estimator:
    executable: trustfly-estimator
    cpu: [1]
  disturbance:
    executable: trustfly-disturbance
    cpu: [0]
  plant:
    executable: trustfly-plant
    cpu: [0]
    after: [disturbance, estimator]   # the controller is READY only once it hears the plant
