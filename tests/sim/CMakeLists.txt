# Closed-loop integration tests through tf::sim::run_embedded, built from the shipped
# scenario files (TRUSTFLY_SOURCE_DIR, set by ctest).
trustfly_test(NAME sim_test
  SOURCES sim_test_support.cpp flip_test.cpp large_attitude_error_test.cpp helix_adaptation_test.cpp
          determinism_test.cpp thesis_ch5_test.cpp learning_controller_test.cpp
  DEPS trustfly::scenario)
# Constant-memory run metrics (exact sums, tracking accumulator, latency histogram).
trustfly_test(NAME sim_metrics_test
  SOURCES running_metrics_test.cpp
  DEPS trustfly::sim
  LABELS unit)
# The controller's checks of what arrives from the wire: external setpoints (envelope,
# hold, failsafe, shaping), the last line of defence on commands, the plant's and the
# learner's inputs.
trustfly_test(NAME wire_input_test
  SOURCES external_reference_test.cpp command_guard_test.cpp received_inputs_test.cpp sim_test_support.cpp
  DEPS trustfly::scenario trustfly::bridge
  LABELS unit)
# Separate binary: it replaces the global allocation functions to count heap use.
trustfly_test(NAME plant_step_alloc_test
  SOURCES plant_step_allocation_test.cpp sim_test_support.cpp
  DEPS trustfly::scenario trustfly::bridge
  LABELS unit)
# Flying on the onboard estimator (state_source: estimated): what reaches the
# controllers, determinism, and the ESN's gain over the nominal law on Table 5.2 A.
trustfly_test(NAME estimated_flight_test
  SOURCES sim_test_support.cpp estimated_flight_test.cpp
  DEPS trustfly::scenario trustfly::bridge)
# The adaptive law on the estimator through the thesis's m and J changes (issue #20):
# the 4.6.3 helix and the 4.6.4 figure-8 bounded on six seeds each.
trustfly_test(NAME adaptive_estimate_test
  SOURCES sim_test_support.cpp adaptive_estimate_test.cpp
  DEPS trustfly::scenario trustfly::bridge)
# The JSON form of the summary (trustfly sim / report / up --json).
trustfly_test(NAME summary_json_test
  SOURCES summary_json_test.cpp
  DEPS trustfly::sim
  LABELS unit)
# Fleet metrics: minimum separation and near-misses (issue 18).
trustfly_test(NAME fleet_metrics_test SOURCES fleet_metrics_test.cpp DEPS trustfly::sim nlohmann_json::nlohmann_json LABELS unit)
