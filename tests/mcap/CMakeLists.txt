trustfly_test(NAME mcap_test SOURCES mcap_roundtrip_test.cpp mcap_errors_test.cpp mcap_recover_test.cpp mcap_metadata_test.cpp
              DEPS trustfly::mcap)
