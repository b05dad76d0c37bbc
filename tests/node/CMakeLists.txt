# The independent reader: Foxglove's npm libraries decode a trustfly-logger recording.
# Needs `scripts/install-node-deps` first (the test fails, naming it, if it was not run).
trustfly_test(NAME node_reader_test SOURCES node_reader_test.cpp DEPS trustfly::dds trustfly::mcap LABELS integration TIMEOUT 120)
add_dependencies(node_reader_test trustfly-logger trustfly)
# trustfly-viewer seen by Foxglove's own client (FoxgloveClient from @foxglove/ws-protocol)
# during a real-time `trustfly up` flight, against what the logger recorded.
trustfly_test(NAME live_view_test SOURCES live_view_test.cpp LABELS integration TIMEOUT 300)
add_dependencies(live_view_test trustfly trustfly-plant trustfly-disturbance trustfly-controller trustfly-logger trustfly-viewer)
# The viewer's browser page in headless Chromium (DevTools protocol over `ws`) during a flight.
trustfly_test(NAME viewer_page_test SOURCES viewer_page_test.cpp LABELS integration TIMEOUT 300)
add_dependencies(viewer_page_test trustfly trustfly-plant trustfly-disturbance trustfly-controller trustfly-logger trustfly-viewer)
