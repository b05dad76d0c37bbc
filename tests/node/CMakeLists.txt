# The independent reader: Foxglove's npm libraries decode a trustfly-logger recording.
# Needs `scripts/install-node-deps` first (the test fails, naming it, if it was not run).
trustfly_test(NAME node_reader_test SOURCES node_reader_test.cpp DEPS trustfly::dds trustfly::mcap LABELS integration TIMEOUT 120)
add_dependencies(node_reader_test trustfly-logger trustfly)
