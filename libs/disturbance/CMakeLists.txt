# Disturbance models: wind, gusts, Dryden turbulence, lumped wrenches, ground effect.
# Pure math (Eigen only). The shared value types (tf/dynamics/types.hpp) are
# header-only, so we take their include directory directly rather than depend on the
# dynamics library target.
trustfly_library(NAME disturbance
  SOURCES
    src/constant_wind.cpp
    src/periodic_wind.cpp
    src/step_gust.cpp
    src/constant_wrench.cpp
    src/sinusoidal_wrench.cpp
    src/gaussian_force.cpp
    src/ground_effect.cpp
    src/dryden_filters.cpp
    src/dryden_turbulence.cpp
    src/disturbance_set.cpp
    src/thesis_scenarios.cpp
  DEPS trustfly::math trustfly::params Eigen3::Eigen)
target_include_directories(trustfly_disturbance PUBLIC ${PROJECT_SOURCE_DIR}/libs/dynamics/include)
