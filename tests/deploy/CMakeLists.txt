trustfly_test(NAME deploy_test SOURCES manifest_test.cpp start_order_test.cpp executables_test.cpp fleet_test.cpp
              DEPS trustfly::deploy trustfly::scenario)
