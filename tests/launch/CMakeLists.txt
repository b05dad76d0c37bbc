trustfly_test(NAME launch_test SOURCES supervision_test.cpp DEPS trustfly::launch LABELS unit)
