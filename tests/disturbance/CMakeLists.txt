trustfly_test(NAME disturbance_test
  SOURCES
    ground_effect_test.cpp
    deterministic_sources_test.cpp
    dryden_filters_test.cpp
    dryden_turbulence_test.cpp
    disturbance_set_test.cpp
  DEPS trustfly::disturbance)
