trustfly_test(NAME scenario_test SOURCES scenario_loader_test.cpp disturbance_loader_test.cpp vehicle_loader_test.cpp nominal_loader_test.cpp DEPS trustfly::scenario)
add_test(NAME parameters_doc_test COMMAND trustfly-param-doc --check ${PROJECT_SOURCE_DIR}/docs/parameters.md)
