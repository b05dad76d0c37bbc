# Closed-loop integration tests through tf::sim::run_embedded, built from the shipped
# scenario files (TRUSTFLY_SOURCE_DIR, set by ctest).
trustfly_test(NAME sim_test
  SOURCES sim_test_support.cpp flip_test.cpp large_attitude_error_test.cpp helix_adaptation_test.cpp
          determinism_test.cpp thesis_ch5_test.cpp learning_controller_test.cpp
  DEPS trustfly::scenario)
