# Scenario files (YAML) -> ScenarioSpec. The only place that knows both YAML and the
# libraries' parameter structs.
trustfly_library(NAME scenario
  SOURCES src/vehicle_loader.cpp src/trajectory_loader.cpp src/controller_loader.cpp src/scenario_loader.cpp
          src/disturbance_loader.cpp src/esn_loader.cpp src/fnn_loader.cpp src/envelope_loader.cpp src/sensor_suite_loader.cpp
  DEPS trustfly::sim trustfly::config)
# docs/parameters.md from the parameter declarations (parameters_doc_test checks it is current).
add_executable(trustfly-param-doc tools/param_doc.cpp)
target_link_libraries(trustfly-param-doc PRIVATE trustfly::scenario trustfly::deploy)
trustfly_warnings(trustfly-param-doc)
