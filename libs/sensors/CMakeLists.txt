# trustfly::sensors: what a real vehicle measures (IMU, position source, barometer, yaw
# source) with datasheet presets, seeded. Pure library: Eigen, tf::math, tf::dynamics
# (the state it samples and the deterministic Gaussian sampler).
trustfly_library(NAME sensors
  SOURCES
    src/sensor_params.cpp
    src/sensor_presets.cpp
    src/sensor_suite.cpp
  DEPS trustfly::dynamics trustfly::math trustfly::params Eigen3::Eigen)
