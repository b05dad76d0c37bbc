trustfly_test(NAME scenario_test SOURCES scenario_loader_test.cpp disturbance_loader_test.cpp vehicle_loader_test.cpp nominal_loader_test.cpp DEPS trustfly::scenario)
