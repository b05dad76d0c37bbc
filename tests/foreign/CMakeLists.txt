# Foreign participants and peers that do not fit: the compatibility watch of libs/dds
# (always), the Fast DDS peer's mission logic and its flight in a network namespace
# (when foreign/ is built).
trustfly_test(NAME dds_compatibility_test SOURCES compatibility_test.cpp DEPS trustfly::dds LABELS integration)

if(TARGET trustfly-fastdds-peer)
  trustfly_test(NAME foreign_mission_test SOURCES mission_test.cpp DEPS trustfly::foreign_mission)

  add_test(NAME foreign_fastdds_mission_test
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fastdds_mission_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # Serial: a lockstep flight of four processes on two shared cores.
  set_tests_properties(foreign_fastdds_mission_test PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS integration
                       RUN_SERIAL TRUE)
  # The same flight in a DDS Security domain: Fast DDS's own security plugins with an
  # operator identity of `trustfly security init` (docs/security.md, "Fast DDS").
  add_test(NAME foreign_fastdds_secure_mission_test
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fastdds_mission_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} secure)
  set_tests_properties(foreign_fastdds_secure_mission_test PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
                       LABELS integration RUN_SERIAL TRUE)
endif()
