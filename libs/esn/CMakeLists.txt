# trustfly::esn: online residual learning with a deep echo state network (thesis Ch. 5):
# deep reservoir (5.2), labels (5.5), sliding-window ridge readout (5.3, Algorithm 2),
# the controller-side compensator (5.10)-(5.12), snapshot checks and the ESP index (5.13).
# Pure math: Eigen and tf::math only.
trustfly_library(NAME esn
  SOURCES
    src/reservoir_config.cpp
    src/readout_config.cpp
    src/deep_reservoir.cpp
    src/quadrotor_io.cpp
    src/label_maker.cpp
    src/sample_window.cpp
    src/sliding_ridge.cpp
    src/learner.cpp
    src/compensator.cpp
    src/snapshot_validation.cpp
    src/esp_index.cpp
    src/readout_history.cpp
    src/esp_trajectories.cpp
    src/frozen_readout.cpp
  DEPS trustfly::math trustfly::params Eigen3::Eigen)
