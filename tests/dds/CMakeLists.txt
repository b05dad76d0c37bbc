add_executable(roundtrip_peer roundtrip_peer.cpp)
target_link_libraries(roundtrip_peer PRIVATE trustfly::dds)
trustfly_warnings(roundtrip_peer)

trustfly_test(NAME dds_process_test SOURCES dds_process_test.cpp DEPS trustfly::dds LABELS integration)
target_compile_definitions(dds_process_test PRIVATE TRUSTFLY_ROUNDTRIP_PEER="$<TARGET_FILE:roundtrip_peer>")
add_dependencies(dds_process_test roundtrip_peer)

trustfly_test(NAME dds_unit_test SOURCES dds_unit_test.cpp heartbeat_cap_test.cpp DEPS trustfly::dds trustfly::idl_text)

add_test(NAME dds_loopback_only_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/loopback_only_test.sh $<TARGET_FILE:roundtrip_peer>)
set_tests_properties(dds_loopback_only_test PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS integration)

trustfly_test(NAME cdr_codec_test SOURCES cdr_codec_test.cpp DEPS trustfly::dds)
trustfly_test(NAME qos_metadata_test SOURCES qos_metadata_test.cpp DEPS trustfly::dds)  # logger <-> replay QoS keys

# Never-blocking writes from a receive thread (libs/dds ordered_writes.hpp) against a stopped peer.
trustfly_test(NAME dds_ordered_writes_test SOURCES ordered_writes_test.cpp DEPS trustfly::dds LABELS integration)
target_compile_definitions(dds_ordered_writes_test PRIVATE TRUSTFLY_ROUNDTRIP_PEER="$<TARGET_FILE:roundtrip_peer>")
add_dependencies(dds_ordered_writes_test roundtrip_peer)
trustfly_test(NAME dds_vehicle_scope_test SOURCES vehicle_scope_test.cpp DEPS trustfly::dds)  # fleets (issue 18)
