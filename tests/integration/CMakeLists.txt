# Multi-process tests: real service executables over real DDS (loopback), pinned to cores.
trustfly_test(NAME lockstep_equivalence_test SOURCES lockstep_equivalence_test.cpp DEPS trustfly::scenario
              LABELS integration TIMEOUT 300)
add_dependencies(lockstep_equivalence_test trustfly-plant trustfly-disturbance trustfly-controller trustfly-estimator)

trustfly_test(NAME replay_test SOURCES replay_test.cpp DEPS trustfly::mcap trustfly::dds LABELS integration TIMEOUT 300)
add_dependencies(replay_test trustfly-logger trustfly trustfly-plant trustfly-disturbance trustfly-controller)
set_tests_properties(replay_test PROPERTIES RUN_SERIAL TRUE)  # discovery races under load cost samples of volatile readers
if(TARGET trustfly-learner)  # the learner service (#5): replayed states and commands reproduce its snapshots
  trustfly_test(NAME replay_learner_test SOURCES replay_learner_test.cpp DEPS trustfly::mcap trustfly::dds
                LABELS integration TIMEOUT 300)
  add_dependencies(replay_learner_test trustfly trustfly-logger trustfly-learner trustfly-plant trustfly-disturbance
                   trustfly-controller)
  # Alone: beside other tests the asynchronous learner's timing depends on the load, and
  # the replay can publish one snapshot more than the recording did.
  set_tests_properties(replay_learner_test PROPERTIES RUN_SERIAL TRUE)
endif()

# trustfly-estimator in real time: lost sensor batches are coasted over and counted.
trustfly_test(NAME estimator_loss_test SOURCES estimator_loss_test.cpp
              DEPS trustfly::scenario trustfly::dds trustfly::bridge trustfly::service LABELS integration TIMEOUT 120)
add_dependencies(estimator_loss_test trustfly-estimator)
set_tests_properties(estimator_loss_test PROPERTIES RUN_SERIAL TRUE)  # paced like the plant

trustfly_test(NAME realtime_failsafe_test SOURCES realtime_failsafe_test.cpp DEPS trustfly::dds
              LABELS integration TIMEOUT 120)
add_dependencies(realtime_failsafe_test trustfly-plant trustfly-disturbance trustfly-controller)
set_tests_properties(realtime_failsafe_test PROPERTIES RUN_SERIAL TRUE)  # wall-clock paced
trustfly_test(NAME up_test SOURCES up_test.cpp DEPS nlohmann_json::nlohmann_json LABELS integration TIMEOUT 300)
add_dependencies(up_test trustfly trustfly-plant trustfly-disturbance trustfly-controller trustfly-learner)
set_tests_properties(up_test PROPERTIES RUN_SERIAL TRUE)  # one flight is wall-clock paced

trustfly_test(NAME learner_test SOURCES learner_test.cpp ../../services/controller/snapshot_receiver.cpp
                      ../../services/controller/adopted_writers.cpp
              DEPS trustfly::scenario trustfly::dds trustfly::bridge trustfly::service LABELS integration TIMEOUT 400)
add_dependencies(learner_test trustfly-plant trustfly-disturbance trustfly-controller trustfly-learner)
set_tests_properties(learner_test PROPERTIES RUN_SERIAL TRUE)  # one flight is wall-clock paced
trustfly_test(NAME logger_test SOURCES logger_test.cpp DEPS trustfly::mcap trustfly::dds trustfly::idl_text trustfly::scenario nlohmann_json::nlohmann_json LABELS integration TIMEOUT 300)
add_dependencies(logger_test trustfly-logger trustfly trustfly-plant trustfly-disturbance trustfly-controller)

# The learner on another "host" (two network namespaces joined by a veth pair).
add_test(NAME two_hosts_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/two_hosts_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(two_hosts_test PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 LABELS integration)
# A fleet over three "hosts" (namespaces on a bridge): deploy/three-hosts, lockstep, bit for bit.
add_test(NAME three_hosts_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/three_hosts_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(three_hosts_test PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 LABELS integration)

# Two vehicles' service sets on one domain, each isolated by the vehicle scope (issue 18).
trustfly_test(NAME fleet_isolation_test SOURCES fleet_isolation_test.cpp DEPS trustfly::scenario trustfly::deploy trustfly::dds
              LABELS integration TIMEOUT 120)
add_dependencies(fleet_isolation_test trustfly-plant trustfly-disturbance trustfly-controller)
# `trustfly up` on a fleet manifest: two vehicles, one logger, the embedded fleet's numbers.
trustfly_test(NAME fleet_up_test SOURCES fleet_up_test.cpp DEPS nlohmann_json::nlohmann_json LABELS integration TIMEOUT 200)
add_dependencies(fleet_up_test trustfly trustfly-plant trustfly-disturbance trustfly-controller trustfly-logger)

# The three-host fleet in real time with network faults on the learners' host (loss,
# delay with jitter, reordering, a partition): netfault gives NFQUEUE'd packets their
# fates (this kernel has no sch_netem), fleet_faults_check reads the fleet's recording.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(NETFILTER_QUEUE QUIET IMPORTED_TARGET libnetfilter_queue)
endif()
if(NETFILTER_QUEUE_FOUND)
  add_executable(netfault ../support/netfault.cpp)
  target_link_libraries(netfault PRIVATE PkgConfig::NETFILTER_QUEUE)
  trustfly_warnings(netfault)
  add_executable(fleet_faults_check fleet_faults_check.cpp)
  target_link_libraries(fleet_faults_check PRIVATE trustfly::mcap trustfly::dds trustfly::bridge nlohmann_json::nlohmann_json)
  trustfly_warnings(fleet_faults_check)
  add_test(NAME fleet_faults_test
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fleet_faults_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(fleet_faults_test PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 LABELS integration RUN_SERIAL TRUE)
  add_dependencies(fleet_faults_check trustfly trustfly-plant trustfly-disturbance trustfly-controller trustfly-learner
                   trustfly-logger netfault)
else()
  message(STATUS "libnetfilter_queue not found (scripts/install-deps): fleet_faults_test not built")
endif()
# One learner process serving a fleet (`learners: shared`): each vehicle its embedded run
# bit for bit in synchronous lockstep; killed, every vehicle it served flies its base law.
trustfly_test(NAME fleet_shared_learner_test SOURCES fleet_shared_learner_test.cpp DEPS nlohmann_json::nlohmann_json
              trustfly::dds LABELS integration TIMEOUT 300)
add_dependencies(fleet_shared_learner_test trustfly trustfly-plant trustfly-disturbance trustfly-controller
                 trustfly-learner)
