# Every IDL <-> library conversion, round trip through CDR (no DDS participant).
trustfly_test(NAME bridge_roundtrip_test SOURCES conversion_roundtrip_test.cpp DEPS trustfly::bridge trustfly::dds LABELS unit)
