# Unit tests of trustfly::esn. Each file checks one part against an independent result
# (from-scratch least squares, analytic labels, hand-built reservoirs); fixed seeds only.
trustfly_test(NAME esn_test
  SOURCES
    config_validation_test.cpp
    deep_reservoir_test.cpp
    fingerprint_test.cpp
    label_maker_test.cpp
    sliding_ridge_test.cpp
    learner_test.cpp
    compensator_test.cpp
    snapshot_validation_test.cpp
    esp_index_test.cpp
    readout_history_test.cpp
    esp_trajectories_test.cpp
  DEPS trustfly::esn trustfly::math)
# Separate binary: it replaces the global allocation functions to count heap use.
trustfly_test(NAME esn_alloc_test
  SOURCES allocation_test.cpp
  DEPS trustfly::esn trustfly::math)
# The frozen (offline) readout: one fit, determinism, its model file.
trustfly_test(NAME esn_frozen_readout_test
  SOURCES frozen_readout_test.cpp
  DEPS trustfly::esn trustfly::math)
