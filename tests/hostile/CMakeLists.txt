# Hostile participants of ours against the real stack (loopback, a domain per test).
add_executable(setpoint-attacker setpoint_attacker.cpp)
target_link_libraries(setpoint-attacker PRIVATE trustfly::scenario trustfly::dds trustfly::bridge CLI11::CLI11)
trustfly_warnings(setpoint-attacker)

trustfly_test(NAME hostile_setpoint_test SOURCES hostile_setpoint_test.cpp DEPS trustfly::dds LABELS integration
              TIMEOUT 400)
add_dependencies(hostile_setpoint_test setpoint-attacker trustfly trustfly-plant trustfly-disturbance
                 trustfly-controller)
set_tests_properties(hostile_setpoint_test PROPERTIES RUN_SERIAL TRUE)  # real time: wall-clock paced
