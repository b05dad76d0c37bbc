# Reference trajectories (flat outputs and attitude-only references). Pure math: Eigen only.
trustfly_library(NAME trajectory
  SOURCES
    src/reference_point.cpp
    src/smooth_step.cpp
    src/hover.cpp
    src/point_to_point.cpp
    src/sinusoidal.cpp
    src/flip.cpp
    src/minimum_snap.cpp
    src/sequence.cpp
    src/shifted.cpp
  DEPS Eigen3::Eigen trustfly::math)
