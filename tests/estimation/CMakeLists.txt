# The error-state Kalman filter: Jacobians against finite differences, NEES/NIS
# consistency over seeds against chi-square bounds, bias convergence, a position
# dropout, and delayed fusion equal to on-time fusion. Fixed seeds throughout.
trustfly_test(NAME estimation_test
  SOURCES jacobian_test.cpp consistency_test.cpp delayed_fusion_test.cpp truth_model.cpp
  DEPS trustfly::estimation trustfly::sensors trustfly::math)
