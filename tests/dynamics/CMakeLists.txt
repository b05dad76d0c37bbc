# Unit tests of trustfly::dynamics: each file checks one model against an analytic or
# independently written result (fixed seeds, no wall-clock thresholds).
trustfly_test(NAME dynamics_test
  SOURCES
    vehicle_params_test.cpp
    mixer_test.cpp
    plant_model_test.cpp
    rigid_body_motion_test.cpp
    integrator_order_test.cpp
    motor_lag_test.cpp
    ground_contact_test.cpp
    mass_schedule_test.cpp
    sensors_test.cpp
    allocation_test.cpp
  DEPS trustfly::dynamics trustfly::math)
