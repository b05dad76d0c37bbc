trustfly_test(NAME launch_test SOURCES supervision_test.cpp vehicle_tracker_test.cpp DEPS trustfly::launch trustfly::scenario
              LABELS unit)
