trustfly_test(NAME trajectory_test
  SOURCES
    smooth_step_test.cpp
    sinusoidal_test.cpp
    flip_test.cpp
    minimum_snap_test.cpp
    sequence_test.cpp
  DEPS trustfly::trajectory trustfly::math)
