# trustfly::estimation: an error-state Kalman filter on SO(3) x R^3 fusing the IMU with
# position, velocity, barometric height and yaw (libs/sensors), delayed fixes included.
# Pure library: Eigen, tf::math.
trustfly_library(NAME estimation
  SOURCES
    src/nav_state.cpp
    src/aiding_model.cpp
    src/eskf.cpp
    src/state_estimator.cpp
    src/onboard_estimator.cpp
  DEPS trustfly::sensors trustfly::dynamics trustfly::math trustfly::params Eigen3::Eigen)
