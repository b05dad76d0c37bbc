# The only library that talks DDS: thin RAII C++ over the Cyclone DDS C API.
file(READ ${PROJECT_SOURCE_DIR}/configs/cyclonedds/loopback.xml TRUSTFLY_LOOPBACK_XML)
# Cyclone takes XML fragments; drop the prolog.
string(REGEX REPLACE "<\\?xml[^>]*\\?>" "" TRUSTFLY_LOOPBACK_XML "${TRUSTFLY_LOOPBACK_XML}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/cyclonedds/loopback.xml)
# The lockstep services' variant: the same with data by unicast only (discovery stays multicast).
string(REPLACE "<AllowMulticast>true</AllowMulticast>" "<AllowMulticast>spdp</AllowMulticast>"
       TRUSTFLY_LOOPBACK_UNICAST_XML "${TRUSTFLY_LOOPBACK_XML}")
if(TRUSTFLY_LOOPBACK_UNICAST_XML STREQUAL TRUSTFLY_LOOPBACK_XML)
  message(FATAL_ERROR "configs/cyclonedds/loopback.xml: expected <AllowMulticast>true</AllowMulticast> to derive "
                      "the unicast-data variant from")
endif()
configure_file(src/builtin_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_config.cpp @ONLY)

trustfly_library(NAME dds
  SOURCES src/error.cpp src/qos.cpp src/participant.cpp src/topic_table.cpp src/types.cpp
          src/endpoint.cpp src/raw.cpp src/cdr_codec.cpp src/matched.cpp src/discovery.cpp src/compatibility.cpp
          src/wire_refusals.cpp src/vehicle_scope.cpp src/waitset.cpp src/heartbeat_cap.cpp src/cdr_peek.cpp src/xcdr2_guard.cpp ${CMAKE_CURRENT_BINARY_DIR}/builtin_config.cpp
  DEPS trustfly::idl CycloneDDS::ddsc
  PRIVATE_DEPS spdlog::spdlog)
target_sources(trustfly_dds PRIVATE src/qos_metadata.cpp)  # QoS <-> MCAP channel metadata (logger, replay)
