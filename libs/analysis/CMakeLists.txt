# trustfly::analysis: post-hoc analysis of a logged ESN flight (thesis 5.5): the logged
# inputs replayed through the rebuilt reservoir (per-layer states), the readout weights
# over time, and the wind magnitude that colours the t-SNE plots (Fig. 5.7). Pure math:
# the log is decoded by libs/runlog (tf/runlog/analysis_log.hpp) into FlightLog.
trustfly_library(NAME analysis
  SOURCES
    src/flight_log.cpp
    src/wind.cpp
    src/replay.cpp
    src/wind_neighbours.cpp
    src/esp_settling.cpp
  DEPS trustfly::esn trustfly::tsne trustfly::params Eigen3::Eigen)
