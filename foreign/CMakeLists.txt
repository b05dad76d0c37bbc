# Participants on other DDS vendors, written only against the published contract
# (idl/trustfly.idl and docs/topics.md). They prove that programs no one here wrote can
# join the stack. Built by default; -DTRUSTFLY_BUILD_FOREIGN=OFF skips them.
option(TRUSTFLY_BUILD_FOREIGN "Build the foreign-vendor participants (needs eProsima Fast DDS)" ON)
if(NOT TRUSTFLY_BUILD_FOREIGN)
  message(STATUS "trustfly: foreign participants not built (TRUSTFLY_BUILD_FOREIGN=OFF)")
  return()
endif()

find_package(fastcdr QUIET)
find_package(fastrtps QUIET)
find_program(TRUSTFLY_FASTDDSGEN fastddsgen)
if(NOT fastcdr_FOUND OR NOT fastrtps_FOUND OR NOT TRUSTFLY_FASTDDSGEN)
  message(FATAL_ERROR
    "TRUSTFLY_BUILD_FOREIGN is ON but eProsima Fast DDS is missing "
    "(fastcdr found: ${fastcdr_FOUND}, fastrtps found: ${fastrtps_FOUND}, fastddsgen: ${TRUSTFLY_FASTDDSGEN}). "
    "Install it with 'bash scripts/install-deps' (Debian: libfastrtps-dev libfastcdr-dev fastddsgen "
    "default-jre-headless), or configure with -DTRUSTFLY_BUILD_FOREIGN=OFF.")
endif()
message(STATUS "trustfly: foreign participants on Fast DDS ${fastrtps_VERSION} (fastddsgen: ${TRUSTFLY_FASTDDSGEN})")

add_subdirectory(fastdds)
