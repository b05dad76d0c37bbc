trustfly_test(NAME control_test
  SOURCES
    desired_attitude_test.cpp
    projection_test.cpp
    gain_condition_test.cpp
    adaptive_controller_test.cpp
    nominal_controller_test.cpp
    compensation_rate_test.cpp
    allocation_test.cpp
    allocation_free_test.cpp
    slow_loop_disturbance_test.cpp
    reference_envelope_test.cpp
  DEPS trustfly::control trustfly::dynamics trustfly::trajectory trustfly::math)

# Which compensation on/off switches the controller service logs (services/controller).
trustfly_test(NAME fallback_log_test SOURCES fallback_log_test.cpp LABELS unit)
