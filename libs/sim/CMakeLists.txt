# Scenario values, the three lockstep roles, the embedded runner and run records.
trustfly_library(NAME sim
  SOURCES src/scenario.cpp src/roles.cpp src/run_record.cpp src/embedded_run.cpp src/summary.cpp src/learning_controller.cpp
          src/residual_model_controller.cpp src/span_metrics.cpp src/exact_sum.cpp src/tracking_accumulator.cpp src/latency_histogram.cpp
          src/external_reference.cpp src/fleet_metrics.cpp src/estimator_role.cpp
  DEPS trustfly::core trustfly::dynamics trustfly::disturbance trustfly::control trustfly::trajectory trustfly::math trustfly::esn trustfly::fnn
       trustfly::sensors trustfly::estimation)
