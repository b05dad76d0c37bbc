# Hostile participants of ours against the real stack (loopback, a domain per test).
add_executable(setpoint-attacker setpoint_attacker.cpp)
target_link_libraries(setpoint-attacker PRIVATE trustfly::scenario trustfly::dds trustfly::bridge CLI11::CLI11)
trustfly_warnings(setpoint-attacker)

trustfly_test(NAME hostile_setpoint_test SOURCES hostile_setpoint_test.cpp DEPS trustfly::dds LABELS integration
              TIMEOUT 400)
add_dependencies(hostile_setpoint_test setpoint-attacker trustfly trustfly-plant trustfly-disturbance
                 trustfly-controller)
set_tests_properties(hostile_setpoint_test PROPERTIES RUN_SERIAL TRUE)  # real time: wall-clock paced

idlc_generate(TARGET trustfly_hostile_idl FILES loose_types.idl WARNINGS no-implicit-extensibility)
add_executable(snapshot_attacker snapshot_attacker.cpp)
target_link_libraries(snapshot_attacker PRIVATE trustfly::dds trustfly_hostile_idl CLI11::CLI11)
trustfly_warnings(snapshot_attacker)

if(TARGET trustfly-learner)
  trustfly_test(NAME hostile_snapshot_test SOURCES hostile_snapshot_test.cpp
                DEPS trustfly::scenario trustfly::dds trustfly::sim LABELS integration hostile TIMEOUT 300)
  add_dependencies(hostile_snapshot_test snapshot_attacker trustfly-plant trustfly-disturbance trustfly-controller
                   trustfly-learner)
  set_tests_properties(hostile_snapshot_test PROPERTIES RUN_SERIAL TRUE)  # wall-clock paced flights
endif()

# The controller's receiver and learner adoption against bad samples, in one process.
trustfly_test(NAME snapshot_receiver_test
              SOURCES snapshot_receiver_test.cpp ../../services/controller/snapshot_receiver.cpp
                      ../../services/controller/adopted_writers.cpp
                      ../../services/controller/learner_adoption.cpp
              DEPS trustfly::dds trustfly::bridge spdlog::spdlog LABELS hostile TIMEOUT 120)

add_executable(state-attacker state_attacker.cpp)
target_link_libraries(state-attacker PRIVATE trustfly::scenario trustfly::dds trustfly::sim trustfly::bridge CLI11::CLI11)
trustfly_warnings(state-attacker)
if(TARGET trustfly-learner)
  # Synchronous lockstep: deterministic, so the attacked run must equal the embedded one.
  trustfly_test(NAME hostile_learner_test SOURCES hostile_learner_test.cpp
                DEPS trustfly::scenario trustfly::dds trustfly::sim trustfly::bridge LABELS integration hostile TIMEOUT 200)
  add_dependencies(hostile_learner_test state-attacker trustfly-plant trustfly-disturbance trustfly-controller
                   trustfly-learner)
endif()

# Heartbeats under many invented service names: `trustfly status` tracks a bounded number.
add_executable(heartbeat-flood heartbeat_flood.cpp)
target_link_libraries(heartbeat-flood PRIVATE trustfly::dds CLI11::CLI11)
trustfly_warnings(heartbeat-flood)
trustfly_test(NAME hostile_heartbeat_test SOURCES hostile_heartbeat_test.cpp
              DEPS trustfly::dds nlohmann_json::nlohmann_json LABELS integration hostile TIMEOUT 120)
add_dependencies(hostile_heartbeat_test heartbeat-flood trustfly)

# Truncated big-endian XCDR2 samples (Cyclone 0.10.2's normaliser overrun), as raw bytes.
add_executable(xcdr2-attacker xcdr2_attacker.cpp)
target_link_libraries(xcdr2-attacker PRIVATE trustfly::dds CLI11::CLI11)
trustfly_warnings(xcdr2-attacker)
# The attacker's two shapes, checked against our own decoder (no DDS), which refuses
# them. Against an unguarded Cyclone 0.10.2 reader they corrupt its heap (docs/trust.md).
trustfly_test(NAME xcdr2_attack_shapes_test SOURCES xcdr2_attack_shapes_test.cpp DEPS trustfly::dds LABELS hostile
              TIMEOUT 60)
add_dependencies(xcdr2_attack_shapes_test xcdr2-attacker)

# The same shapes against the live stack: libs/dds's guard refuses them before Cyclone's
# normaliser (tf/dds/xcdr2_guard.hpp); the flight must equal the embedded run.
if(TARGET trustfly-learner)
  trustfly_test(NAME hostile_xcdr2_test SOURCES hostile_xcdr2_test.cpp
                DEPS trustfly::scenario trustfly::dds trustfly::sim LABELS integration hostile TIMEOUT 300)
  add_dependencies(hostile_xcdr2_test xcdr2-attacker trustfly-plant trustfly-disturbance trustfly-controller
                   trustfly-learner)
endif()
