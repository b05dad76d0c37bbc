# Flight control laws (thesis Ch. 4 adaptive geometric / log-map, Ch. 5 nominal
# geometric) and control allocation. Pure math: Eigen only.
trustfly_library(NAME control
  SOURCES
    src/desired_attitude.cpp
    src/projection.cpp
    src/gain_condition.cpp
    src/lyapunov.cpp
    src/adaptive_geometric_controller.cpp
    src/nominal_geometric_controller.cpp
    src/allocation.cpp
    src/failsafe.cpp
  DEPS Eigen3::Eigen trustfly::params trustfly::math trustfly::trajectory trustfly::dynamics)
